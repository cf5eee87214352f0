if(TARGET pronk)
  pronk_add_test(test_cli_info SOURCES app/test_cli_info.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_cli_info pronk)
endif()
