# IDL layout checks: file parsing only, no DDS needed.
lanegeo_add_gtest(NAME test_idl_layout SOURCES test_idl_layout.cpp LABELS unit)
