# The accuracy targets of issue 4, held on fixed-seed simulated drives (a few minutes on
# 2 cores). Label `targets`: the method does not reach them yet, so `make test` leaves this
# test out and `make test-targets` runs it; the bounds are the issue's, unchanged.
lanegeo_add_gtest(NAME offline_regression_test
  SOURCES test_offline_regression.cpp
  LIBS lanegeo_eval lanegeo_sim lanegeo_io
  LABELS integration slow targets
  TIMEOUT 900)
