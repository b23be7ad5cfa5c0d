add_subdirectory(unit)
if(LANEGEO_WITH_DDS)
  add_subdirectory(integration)
endif()
