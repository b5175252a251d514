# Cython declarations of the C core, mirroring include/aoa3d.h.
# Every function is nogil: the core touches no Python object and no global
# state, so batch loops run with the GIL released.

cdef extern from "aoa3d.h" nogil:
    # Compile-time constants (AOA_MAX_UAVS comes from -DAOA_MAX_UAVS, which
    # aoa3d_dep passes to this extension exactly as to the core library).
    enum: AOA_MAX_UAVS
    enum: AOA_MIN_UAVS
    const unsigned AOA_MAX_ITERATIONS
    const unsigned AOA_MAX_PASSES
    const unsigned AOA_FDE_MAX_EXCLUSIONS
    const char *AOA3D_VERSION_STRING

    ctypedef enum aoa_status:
        AOA_OK
        AOA_ERR_NULL
        AOA_ERR_TOO_FEW
        AOA_ERR_TOO_MANY
        AOA_ERR_NONFINITE
        AOA_ERR_RANGE
        AOA_ERR_ILL_CONDITIONED
        AOA_ERR_ITERATIONS
        AOA_ERR_OVERFLOW
        AOA_ERR_DEGENERATE
        AOA_ERR_SIGMA
        AOA_ERR_DIRECTION
        AOA_ERR_CAPACITY
        AOA_ERR_STATE
        AOA_ERR_UNTRUSTED
        AOA_ERR_EXCLUSIONS
        AOA_ERR_PFA
        AOA_ERR_SELFTEST
        AOA_ERR_ATTITUDE
        AOA_ERR_GATED
        AOA_ERR_TIME
        AOA_ERR_GAP
        AOA_ERR_CONFIG

    const char *aoa_status_name(int status)

    # Opaque to Python: the fields are private (only the size matters,
    # for malloc).
    ctypedef struct aoa_state_f32:
        pass
    ctypedef struct aoa_state_f64:
        pass

    ctypedef struct aoa_cis_result_f32:
        float position[3]
        float radius
        float sigma2_paper
        float sigma2

    ctypedef struct aoa_cis_result_f64:
        double position[3]
        double radius
        double sigma2_paper
        double sigma2

    ctypedef struct aoa_msd_wls_result_f32:
        float position[3]
        float covariance[6]
        float sigma2

    ctypedef struct aoa_msd_wls_result_f64:
        double position[3]
        double covariance[6]
        double sigma2

    # Incremental API (aoa_reset_*, aoa_cis_*, aoa_msd_wls_* are macros of
    # the header: they pass the capacity this module was compiled with)
    aoa_status aoa_reset_f32(aoa_state_f32 *s)
    aoa_status aoa_reset_f64(aoa_state_f64 *s)
    aoa_status aoa_add_f32(aoa_state_f32 *s, const float *pos, float az,
                           float el)
    aoa_status aoa_add_f64(aoa_state_f64 *s, const double *pos, double az,
                           double el)
    aoa_status aoa_solve_msd_ls_f32(const aoa_state_f32 *s, float *out)
    aoa_status aoa_solve_msd_ls_f64(const aoa_state_f64 *s, double *out)
    aoa_status aoa_solve_cis_f32(const aoa_state_f32 *s, unsigned iterations,
                                 const float *init, aoa_cis_result_f32 *out)
    aoa_status aoa_solve_cis_f64(const aoa_state_f64 *s, unsigned iterations,
                                 const double *init, aoa_cis_result_f64 *out)
    aoa_status aoa_solve_msd_wls_f32(const aoa_state_f32 *s, unsigned passes,
                                 const float *sigma, aoa_msd_wls_result_f32 *out)
    aoa_status aoa_solve_msd_wls_f64(const aoa_state_f64 *s, unsigned passes,
                                 const double *sigma, aoa_msd_wls_result_f64 *out)

    # The boot-time self-test (macros of the header: they pass the
    # capacity this module was compiled with)
    aoa_status aoa_selftest_f32(aoa_state_f32 *work, unsigned *failed) nogil
    aoa_status aoa_selftest_f64(aoa_state_f64 *work, unsigned *failed) nogil

    # One-shot API over arrays: `pos` is `const T pos[][3]` in C.
    aoa_status aoa_msd_ls_f32(const float (*pos)[3], const float *az,
                              const float *el, size_t m, float *out)
    aoa_status aoa_msd_ls_f64(const double (*pos)[3], const double *az,
                              const double *el, size_t m, double *out)
    aoa_status aoa_cis_f32(const float (*pos)[3], const float *az,
                           const float *el, size_t m, unsigned iterations,
                           const float *init, aoa_state_f32 *work,
                           aoa_cis_result_f32 *out)
    aoa_status aoa_cis_f64(const double (*pos)[3], const double *az,
                           const double *el, size_t m, unsigned iterations,
                           const double *init, aoa_state_f64 *work,
                           aoa_cis_result_f64 *out)
    aoa_status aoa_msd_wls_f32(const float (*pos)[3], const float *az,
                               const float *el, size_t m, unsigned passes,
                               const float *sigma, aoa_state_f32 *work,
                               aoa_msd_wls_result_f32 *out)
    aoa_status aoa_msd_wls_f64(const double (*pos)[3], const double *az,
                               const double *el, size_t m, unsigned passes,
                               const double *sigma, aoa_state_f64 *work,
                               aoa_msd_wls_result_f64 *out)

    # Direction-vector input (aoa_cis_dir_*, aoa_msd_wls_dir_* are macros
    # too, as aoa_cis_* above)
    aoa_status aoa_add_dir_f32(aoa_state_f32 *s, const float *pos,
                               const float *dir)
    aoa_status aoa_add_dir_f64(aoa_state_f64 *s, const double *pos,
                               const double *dir)
    aoa_status aoa_msd_ls_dir_f32(const float (*pos)[3],
                                  const float (*dir)[3], size_t m, float *out)
    aoa_status aoa_msd_ls_dir_f64(const double (*pos)[3],
                                  const double (*dir)[3], size_t m,
                                  double *out)
    aoa_status aoa_cis_dir_f32(const float (*pos)[3], const float (*dir)[3],
                               size_t m, unsigned iterations,
                               const float *init, aoa_state_f32 *work,
                               aoa_cis_result_f32 *out)
    aoa_status aoa_cis_dir_f64(const double (*pos)[3],
                               const double (*dir)[3], size_t m,
                               unsigned iterations, const double *init,
                               aoa_state_f64 *work, aoa_cis_result_f64 *out)
    aoa_status aoa_msd_wls_dir_f32(const float (*pos)[3],
                                   const float (*dir)[3], size_t m,
                                   unsigned passes, const float *sigma,
                                   aoa_state_f32 *work,
                                   aoa_msd_wls_result_f32 *out)
    aoa_status aoa_msd_wls_dir_f64(const double (*pos)[3],
                                   const double (*dir)[3], size_t m,
                                   unsigned passes, const double *sigma,
                                   aoa_state_f64 *work,
                                   aoa_msd_wls_result_f64 *out)

    ctypedef struct aoa_fde_result_f32:
        float position[3]
        float covariance[6]
        float statistic
        float threshold
        unsigned n_excluded
        unsigned char excluded[AOA_MAX_UAVS]

    ctypedef struct aoa_fde_result_f64:
        double position[3]
        double covariance[6]
        double statistic
        double threshold
        unsigned n_excluded
        unsigned char excluded[AOA_MAX_UAVS]

    # Per-UAV noise, position sigmas, FDE (one-shot forms; macros, as
    # aoa_cis_* above)
    aoa_status aoa_msd_wls_uav_f32(const float (*pos)[3], const float *az,
                                   const float *el, size_t m, unsigned passes,
                                   const float (*sigma)[2],
                                   const float *pos_sigma,
                                   aoa_state_f32 *work,
                                   aoa_msd_wls_result_f32 *out)
    aoa_status aoa_msd_wls_uav_f64(const double (*pos)[3], const double *az,
                                   const double *el, size_t m, unsigned passes,
                                   const double (*sigma)[2],
                                   const double *pos_sigma,
                                   aoa_state_f64 *work,
                                   aoa_msd_wls_result_f64 *out)
    aoa_status aoa_fde_f32(const float (*pos)[3], const float *az,
                           const float *el, size_t m, unsigned passes,
                           const float (*sigma)[2], const float *pos_sigma,
                           unsigned max_exclusions, float pfa,
                           aoa_state_f32 *work, aoa_fde_result_f32 *out)
    aoa_status aoa_fde_f64(const double (*pos)[3], const double *az,
                           const double *el, size_t m, unsigned passes,
                           const double (*sigma)[2], const double *pos_sigma,
                           unsigned max_exclusions, double pfa,
                           aoa_state_f64 *work, aoa_fde_result_f64 *out)
    aoa_status aoa_msd_wls_uav_dir_f32(const float (*pos)[3],
                                       const float (*dir)[3], size_t m,
                                       unsigned passes,
                                       const float (*sigma)[2],
                                       const float *pos_sigma,
                                       aoa_state_f32 *work,
                                       aoa_msd_wls_result_f32 *out)
    aoa_status aoa_msd_wls_uav_dir_f64(const double (*pos)[3],
                                       const double (*dir)[3], size_t m,
                                       unsigned passes,
                                       const double (*sigma)[2],
                                       const double *pos_sigma,
                                       aoa_state_f64 *work,
                                       aoa_msd_wls_result_f64 *out)
    aoa_status aoa_fde_dir_f32(const float (*pos)[3], const float (*dir)[3],
                               size_t m, unsigned passes,
                               const float (*sigma)[2],
                               const float *pos_sigma,
                               unsigned max_exclusions, float pfa,
                               aoa_state_f32 *work, aoa_fde_result_f32 *out)
    aoa_status aoa_fde_dir_f64(const double (*pos)[3],
                               const double (*dir)[3], size_t m,
                               unsigned passes, const double (*sigma)[2],
                               const double *pos_sigma,
                               unsigned max_exclusions, double pfa,
                               aoa_state_f64 *work, aoa_fde_result_f64 *out)

    # The tracker
    ctypedef struct aoa_track_config_f32:
        float q
        float vel_sigma
        float pfa
        float max_dt
    ctypedef struct aoa_track_config_f64:
        double q
        double vel_sigma
        double pfa
        double max_dt
    ctypedef struct aoa_track_f32:
        unsigned int magic
        float t
        float x[6]
        float cov[21]
    ctypedef struct aoa_track_f64:
        unsigned int magic
        double t
        double x[6]
        double cov[21]
    aoa_status aoa_track_init_f32(aoa_track_f32 *tr,
                                  const aoa_track_config_f32 *cfg, float t0,
                                  const float *pos, const float *cov)
    aoa_status aoa_track_init_f64(aoa_track_f64 *tr,
                                  const aoa_track_config_f64 *cfg, double t0,
                                  const double *pos, const double *cov)
    aoa_status aoa_track_start_wls_f32(aoa_track_f32 *tr,
                                       const aoa_track_config_f32 *cfg,
                                       float t0, const aoa_state_f32 *s,
                                       unsigned passes, const float *sigma)
    aoa_status aoa_track_start_wls_f64(aoa_track_f64 *tr,
                                       const aoa_track_config_f64 *cfg,
                                       double t0, const aoa_state_f64 *s,
                                       unsigned passes, const double *sigma)
    aoa_status aoa_track_predict_f32(aoa_track_f32 *tr, float t)
    aoa_status aoa_track_predict_f64(aoa_track_f64 *tr, double t)
    aoa_status aoa_track_update_f32(aoa_track_f32 *tr, float t,
                                    const float *pos, float az, float el,
                                    const float *sigma, float pos_sigma,
                                    float *nis)
    aoa_status aoa_track_update_f64(aoa_track_f64 *tr, double t,
                                    const double *pos, double az, double el,
                                    const double *sigma, double pos_sigma,
                                    double *nis)
    aoa_status aoa_track_update_dir_f32(aoa_track_f32 *tr, float t,
                                        const float *pos, const float *dir,
                                        const float *sigma, float pos_sigma,
                                        float *nis)
    aoa_status aoa_track_update_dir_f64(aoa_track_f64 *tr, double t,
                                        const double *pos, const double *dir,
                                        const double *sigma,
                                        double pos_sigma, double *nis)

    # Portable sine and cosine
    void aoa_sincos_f32(float x, float *s, float *c)
    void aoa_sincos_f64(double x, double *s, double *c)

    # Frames: a body-frame bearing and the attitude into ENU (issue 24)
    aoa_status aoa_body_to_enu_f32(const float *q, const float *mount,
                                   const float *dir_body, float *out)
    aoa_status aoa_body_to_enu_f64(const double *q, const double *mount,
                                   const double *dir_body, double *out)
    aoa_status aoa_body_azel_to_enu_f32(const float *q, const float *mount,
                                        float az, float el, float *out)
    aoa_status aoa_body_azel_to_enu_f64(const double *q, const double *mount,
                                        double az, double el, double *out)
