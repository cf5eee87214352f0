pronk_add_test(test_model UNIT SOURCES model/test_robot_model.cpp model/test_robot_model_outside_data.cpp
               model/test_robot_description.cpp LIBS pronk_model)
