# The DDS edge without a network: type names and conversions.
if(NOT LANEGEO_WITH_DDS)
  return()
endif()
lanegeo_add_gtest(NAME test_dds_type_names SOURCES test_type_names.cpp LIBS lanegeo_dds LABELS unit)
lanegeo_add_gtest(NAME test_dds_convert SOURCES test_convert.cpp LIBS lanegeo_dds LABELS unit)
lanegeo_add_gtest(NAME test_dds_topics SOURCES test_topics.cpp LIBS lanegeo_dds LABELS unit)
lanegeo_add_gtest(NAME test_dds_fleet_convert SOURCES test_fleet_convert.cpp LIBS lanegeo_dds LABELS unit)
lanegeo_add_gtest(NAME test_dds_type_support SOURCES test_type_support.cpp LIBS lanegeo_dds LABELS unit)
