# Unit tests of lanegeo_relax: the CSDP wrapper on SDPs with hand-computed optima, and the
# window relaxation on small windows with planted outliers where it is tight, and the
# preset's reproducibility.
foreach(t sdp_solver convex_relaxation)
  lanegeo_add_gtest(NAME relax_${t}_test SOURCES test_${t}.cpp LIBS lanegeo_relax LABELS unit)
endforeach()
# The convex_relaxation preset over a short generated drive, twice, in two heap layouts.
lanegeo_add_gtest(NAME relax_reproducible_test SOURCES test_relaxation_reproducible.cpp
  LIBS lanegeo_relax lanegeo_sim LABELS unit)
