# The Python module (python/), tested with Debian's python3 and pytest (python3-pytest):
# one CTest test per tests/python/test_*.py. The tests compare the module with the built
# pronk executable, which they find through PRONK_EXECUTABLE.
if(PRONK_WITH_PYTHON AND TARGET pronk_python AND TARGET pronk)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(f ${python_tests})
    get_filename_component(stem ${f} NAME_WE)
    add_test(NAME python_${stem}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_${stem} PROPERTIES
      LABELS "python"
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PRONK_EXECUTABLE=$<TARGET_FILE:pronk>;PRONK_SOURCE_DIR=${PRONK_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
