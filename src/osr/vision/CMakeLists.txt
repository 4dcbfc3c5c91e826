find_path(OSR_FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(OSR_FFTW3F_LIBRARY fftw3f REQUIRED)
find_library(OSR_FFTW3F_THREADS_LIBRARY fftw3f_threads REQUIRED)

osr_add_library(vision
  SOURCES
    detection_metrics.cpp
    eigen_model.cpp
    subspace_detector.cpp
    template_cutting.cpp
    litter_proposals.cpp
    platt_scaling.cpp
    litter_svm.cpp
    litter_cnn.cpp
    litter_verifier.cpp
    box_refiner.cpp
    litter_cascade.cpp
    lrf_fusion.cpp
    hue_model.cpp
    camshift_tracker.cpp
    track_loss.cpp
    object_identities.cpp
    track_loop.cpp
  DEPS osr_core osr_geometry Eigen3::Eigen opencv_core opencv_imgproc opencv_ml opencv_objdetect opencv_video
  PRIVATE_DEPS ${OSR_FFTW3F_THREADS_LIBRARY} ${OSR_FFTW3F_LIBRARY} Threads::Threads dlib::dlib)
target_include_directories(osr_vision PRIVATE ${OSR_FFTW3_INCLUDE_DIR})
# Its Impl holds FFTW buffers whose deleters live in an anonymous namespace, which GCC rejects
# (-Wsubobject-linkage) in a file included into a unity batch: it compiles on its own.
set_source_files_properties(subspace_detector.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# dlib's dnn templates are the heaviest header set in the project: one file of its own.
set_source_files_properties(litter_cnn.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

osr_add_test(vision_test
  SOURCES
    vision_bad_options_test.cpp
    detection_metrics_test.cpp
    eigen_model_test.cpp
    subspace_detector_test.cpp
    template_cutting_test.cpp
    box_refiner_test.cpp
    litter_cascade_test.cpp
    litter_svm_test.cpp
    litter_cnn_test.cpp
    lrf_fusion_test.cpp
    hue_model_test.cpp
    camshift_tracker_test.cpp
    track_loop_test.cpp
  DEPS osr_vision osr_synthetic)
