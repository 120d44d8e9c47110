if(NOT HAVE_EIGEN)
  ocv_module_disable(beem)  # the estimator's small dense algebra is written with Eigen
endif()
set(the_description "Balanced Exploration and Exploitation Model search for epipolar geometry")
ocv_define_module(beem opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_flann opencv_calib3d WRAP python)
