# Evaluations against truth and benchmark cases, returning typed results; the tools parse
# options, call one of these and print.
osr_add_library(eval
  SOURCES
    bench_report.cpp
    detect_bench.cpp
    detect_cascade.cpp
    cascade_bench.cpp
    detect_photos.cpp
    photo_cascade.cpp
    sim_real_montage.cpp
    detect_scenes.cpp
    fft_lower_bound.cpp
    peak_memory.cpp
    rank_correlation.cpp
    scan_bench.cpp
    scan_eval.cpp
    scan_evaluation.cpp
    simulator_templates.cpp
    sim_stereo_pair.cpp
    stereo_baselines.cpp
    stereo_bench.cpp
    stereo_eval.cpp
  DEPS osr_core osr_geometry osr_lrf osr_cloud osr_vision osr_head osr_sim osr_io
       osr_synthetic osr_stereo nlohmann_json::nlohmann_json ${OSR_FFTW3F_LIBRARY} Threads::Threads)
target_include_directories(osr_eval PRIVATE ${OSR_FFTW3_INCLUDE_DIR})

osr_add_test(eval_test
  SOURCES
    bench_report_test.cpp
    rank_correlation_test.cpp
    scan_bench_test.cpp
    scan_eval_test.cpp
    scan_evaluation_test.cpp
    detect_fusion_test.cpp
    stereo_eval_test.cpp
    detect_split_test.cpp
    photo_cascade_test.cpp
    street_look_test.cpp
  DEPS osr_eval)

# The track loop's detector adapter, its JSON, and the tracking evaluation (issue 12).
target_sources(osr_eval PRIVATE subspace_box_detector.cpp track_json.cpp track_scoring.cpp
               peer_trackers.cpp track_eval.cpp track_bench.cpp)
# OpenCV contrib's CSRT and KCF, the loop's peers: evaluation and benchmark only.
target_link_libraries(osr_eval PRIVATE opencv_tracking opencv_video)
if(OSR_BUILD_TESTS)
  target_sources(eval_test PRIVATE track_scoring_test.cpp)
endif()

# `osr run`'s one call on a sensor head and its JSON (issue 16).
target_sources(osr_eval PRIVATE head_run.cpp)
# The Fig. 3 pipeline on simulated streets: osr demo, osr eval pick (issue 14).
target_sources(osr_eval PRIVATE pick_eval.cpp)
target_link_libraries(osr_eval PUBLIC osr_pipeline osr_robot)
