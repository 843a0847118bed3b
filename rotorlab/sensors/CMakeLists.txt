rotorlab_add_module(sensors
  SOURCES
    sensor_params.cc
    sample_clock.cc
    biased_vector_noise.cc
    gyro.cc
    attitude_sensor.cc
    accelerometer.cc
    gps.cc
    lidar_altimeter.cc
    sensor_suite.cc
  DEPS core dynamics)
