osr_add_library(cloud
  SOURCES
    normals.cpp
    knn_normals.cpp
    point_neighbours.cpp
    plane.cpp
    psf.cpp
    rht.cpp
    segmentation.cpp
    bottle_posture.cpp
    scan_measurement.cpp
  DEPS osr_geometry)

osr_add_test(cloud_test
  SOURCES
    cloud_bad_options_test.cpp
    normals_test.cpp
    plane_test.cpp
    psf_test.cpp
    rht_test.cpp
    bottle_posture_test.cpp
    scan_measurement_test.cpp
    segmentation_test.cpp
    unorganised_test.cpp
  DEPS osr_cloud osr_synthetic)
