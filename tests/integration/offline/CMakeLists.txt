# The accuracy targets of issue 4, held on fixed-seed simulated drives (label slow: a few
# minutes on 2 cores).
lanegeo_add_gtest(NAME offline_regression_test
  SOURCES test_offline_regression.cpp
  LIBS lanegeo_eval lanegeo_sim lanegeo_io
  LABELS integration slow
  TIMEOUT 900)
