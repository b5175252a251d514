"""pyaoa_study: the paper study of aoa3d, a client of the ``pyaoa`` library.

Reruns the simulations of Shi, Li, Wu, Yan and Shu, "Low-Complexity
Three-Dimensional AOA-Cross Geometric Center Localization Methods via
Multi-UAV Network", Drones 2023, 7(5), 318, doi:10.3390/drones7050318
(Section V: Figs. 3-5, the noise-level estimate), adds
the evidence for MSD-WLS, decides the paper's claims C1-C7 from the
measurements, writes ``REPRODUCTION.md`` (into ``docs/`` with
``--update-docs``) and says whether the committed results were reproduced.  It uses only the public
API of ``pyaoa`` (``msd_ls``, ``cis``, ``msd_wls``, the status codes).

Modules, by what they hold:

* :mod:`~pyaoa_study.scenario`: the paper's Monte Carlo geometry and noise;
* :mod:`~pyaoa_study.crlb`: the Cramer-Rao bound from the measurement model;
* :mod:`~pyaoa_study.baselines`: conventional LS, BR-PLE and the MLE
  (NumPy), the methods the paper compares against; :mod:`~pyaoa_study.mle`
  holds the MLE (and its bearing-convention check),
  :mod:`~pyaoa_study.planes` the plane system they share;
* :mod:`~pyaoa_study.sigmas`: the one spelling of noise arguments,
  ``sigma`` (standard deviation, radians; per case or per UAV);
* :mod:`~pyaoa_study.methods`: every estimator by its table name;
* :mod:`~pyaoa_study.stats`: errors in dB, standard errors, NEES references;
* :mod:`~pyaoa_study.experiments`: one function per experiment, plain data;
* :mod:`~pyaoa_study.claims`: criteria and verdicts of C1-C7;
* :mod:`~pyaoa_study.engine`: the chunked, seeded Monte Carlo behind every
  experiment and its runners (serial, a process pool, Dask), the same
  bits whichever runs the chunks;
* :mod:`~pyaoa_study.rare` and :mod:`~pyaoa_study.rare_report`: FDE's
  false-alarm rate at pfa 1e-4 to 1e-6 with Clopper-Pearson intervals;
* :mod:`~pyaoa_study.figures`: figure files, formats, y range and
  off-scale notes (matplotlib, optional); :mod:`~pyaoa_study.figplots`:
  the drawing of each figure; :mod:`~pyaoa_study.figstyle`: their one
  look (print sizes, fonts, greyscale-distinct series);
* :mod:`~pyaoa_study.report`: the facts of REPRODUCTION.md, rendered from
  ``docs/templates/REPRODUCTION.md.in``;
* :mod:`~pyaoa_study.reproduce`: run, then write CSVs, figures, report;
* :mod:`~pyaoa_study.compare`: this run against the committed results,
  within Monte Carlo error, a verdict per figure and claim;
* :mod:`~pyaoa_study.outdir`: the default output directory
  (``build/reproduction``, scratch for any run but the canonical one) and
  the write check before the work;
* :mod:`~pyaoa_study.cli`: the ``reproduce`` subcommand, ``main(argv)``.

Run from a checkout with ``<repo>/study`` on ``sys.path`` (``python -m
pyaoa reproduce`` does that), or ``python -m pyaoa_study``.
"""
