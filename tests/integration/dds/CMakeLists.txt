# Real DDS between participants on the loopback profile.
lanegeo_add_gtest(NAME test_dds_roundtrip SOURCES test_dds_roundtrip.cpp
                  LIBS lanegeo_dds LABELS integration TIMEOUT 120)
lanegeo_add_gtest(NAME test_loopback_profile SOURCES test_loopback_profile.cpp
                  LIBS lanegeo_dds LABELS integration TIMEOUT 120)
# The fault-injecting transport (replay --drop-percent): exact seeded drops, repairs, counts.
lanegeo_add_gtest(NAME test_dds_wire_faults SOURCES test_wire_faults.cpp
                  LIBS lanegeo_dds LABELS integration TIMEOUT 120)
