# Tests of analysis/identify (bench logs, the bench simulation, the fit, the fitted design) and
# of `blue fit` run in-process.
blue_add_test(NAME test_identify
  SOURCES bench_log.test.cpp fit.test.cpp fit_cli.test.cpp bench_tests.test.cpp
  LIBS blue::analysis blue_cli)
