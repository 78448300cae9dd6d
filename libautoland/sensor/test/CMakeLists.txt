autoland_add_test(NAME sensor_test SOURCES sensor_test.cpp LIBS autoland::sensor)
