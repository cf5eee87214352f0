pronk_add_test(test_model UNIT SOURCES model/test_robot_model.cpp LIBS pronk_model)
