aoa3d_inc = include_directories('.')
install_headers('aoa3d.h')
