#pragma once
// `osr bench scan`: PSF and RHT floor extraction at 20k, 100k and 400k points, beside a
// baseline floor segmenter (PCL's RANSAC when built with -DOSR_BUILD_PCL_BENCH=ON), with
// floor-inlier F1 against the synthetic scene's truth labels. Every case times the whole plane
// extraction from the grid's points: PSF's and RHT's normals included (RANSAC needs none); only
// the baseline's copy of the points into its own cloud type is made beforehand. All take the
// points within the same 10 mm of their plane as inliers.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "osr/cloud/plane.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/eval/bench_report.hpp"

namespace osr::eval {

inline constexpr double kInlierDistance = 0.010;  // m: RANSAC's distance threshold, for all

inline constexpr const char* kScanBenchNote =
    "times: the whole plane extraction from the grid points; PSF and RHT include their local "
    "normals (RANSAC uses none); all methods: inliers within 10 mm of the plane";

// A baseline: given a grid and the inlier distance, does its untimed set-up and returns the
// timed call, which gives the grid indices of the floor's inliers.
using FloorBaseline = std::function<std::function<std::vector<std::size_t>()>(
    const PointGrid& grid, double inlier_distance)>;

// A street scene: floor, a wall 2.5 m ahead, three bottles; `points` grid points (485 beams ×
// rows, the tilt step shrunk to fit). Seeded: the same grid every run.
PointGrid scan_bench_cloud(int points);

// F1 of `inliers` against the valid points labelled floor; 0 when either is empty.
double floor_f1(const PointGrid& grid, const std::vector<std::size_t>& inliers);

// The inliers of the first plane within 20° of z (the floor), or none.
std::vector<std::size_t> floor_inliers(const cloud::PlaneSet& planes);

// Times every case (`runs` timed runs each); the baseline's cases when it is given. The
// unorganised cases (issue 15) take the 100k cloud's points shuffled into one row: PSF with
// its k-d-tree normals (the tree's build timed too), and `normals_baseline` (PCL's normals +
// RANSAC on the same points) when given.
BenchReport bench_scan(int runs, const FloorBaseline& baseline = {},
                       const FloorBaseline& normals_baseline = {});

}  // namespace osr::eval
