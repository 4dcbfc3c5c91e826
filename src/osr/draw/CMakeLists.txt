# Every picture osr makes for a person, in one place: the demo's forward scan, the simulator's
# quick-look, a measured scan's views, detections on an image.
osr_add_library(draw
  SOURCES
    detections_view.cpp
    litter_view.cpp
    eigen_montage.cpp
    geometry_demo_view.cpp
    quicklook.cpp
    scan_views.cpp
  DEPS osr_core osr_geometry osr_cloud osr_vision osr_sim opencv_core opencv_imgproc)

osr_add_test(draw_test
  SOURCES
    eigen_montage_test.cpp
    geometry_demo_view_test.cpp
  DEPS osr_draw osr_synthetic)

# The track loop's frames (issue 12).
target_sources(osr_draw PRIVATE track_view.cpp)

# The pipeline's rear monitor (issue 14).
target_sources(osr_draw PRIVATE rear_monitor.cpp)
