#pragma once
// Eigenspace bottle detection (the chapter's §3.1.2, ALGORITHMS.md §3.3): the score
//   R(x) = Σ_{i=0..K} (u_iᵀ p̃)² / (p̃ᵀ p̃)                                      (Eq. 18)
// of the zero-mean patch p̃ under the template window at every valid position x of a
// grayscale frame, for all K+1 eigen-images at once by FFT correlation (FFTW, single
// precision; eigen-image spectra precomputed per pyramid level at construction), with Σp and
// Σp² from integral images so the mean subtraction is exact. Then the threshold R_th, local
// maxima, an image pyramid for scale (§12.6) and non-maximum suppression across levels.

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/vision/eigen_model.hpp"

namespace osr::vision {

struct DetectorOptions {
  double threshold = 0.7;  // R_th: keep positions with R ≥ this (the chapter's 0.7)
  // Image scales searched (frame resized by each factor before scoring). A bottle whose image
  // is the template size is found at 1; one 4× larger (4× nearer: 500 mm vs 2000 mm) at 0.25.
  // Default: 1 · 2^(−j/3), j = 0 … 6, covering that 4× range in steps of 26 %.
  std::vector<double> scales = {1.0, 0.7937, 0.63, 0.5, 0.3969, 0.315, 0.25};
  bool transposed_too = false;  // also search the transposed frame (bottles along the other axis)
  double nms_iou = 0.3;         // a detection overlapping a stronger one by IoU > this is dropped
  // Second test on each candidate: its approximate NCC with the best training template
  // (nearest_template) must reach this. R only says the patch lies near the span of the
  // templates; this says it is near one of them. 0: off (the chapter's R test alone).
  double min_ncc = 0.0;
  double min_patch_variance = 0.25;  // gray levels²: flatter patches score R = 0 (§3.4 guard)
  int max_detections = 50;           // keep at most this many, strongest first
  int threads = 2;                   // worker threads for the K+1 correlations (≥ 1)
  bool measure_plans = false;        // FFTW_MEASURE (slower start, maybe faster frames) vs ESTIMATE
  std::string validate() const;
};

struct Detection {
  // The object's box in frame pixels (x, y, w, h): the object box of the training template
  // nearest the patch in the eigenspace (EigenModel::template_boxes), mapped through the window.
  cv::Rect2d box;
  cv::Rect2d window;        // the template window in frame pixels, at the found scale
  int template_index = -1;  // the training template of highest approximate NCC with the patch
  double ncc = 0;           // that approximate NCC (nearest_template)
  double score = 0;         // R of Eq. 18, in [0, 1]
  double scale = 1;         // pyramid scale at which it was found (box = window / scale)
  bool transposed = false;  // found in the transposed frame
};

// Eq. 18 evaluated directly (a dot product per eigen-image) for the window whose top-left
// pixel is (x, y) in a CV_8UC1 image; the reference the FFT path is tested against. Flat
// patches (variance below min_patch_variance) give 0.
double direct_score(const EigenModel& model, const cv::Mat& gray, int x, int y,
                    double min_patch_variance = DetectorOptions{}.min_patch_variance);

// Owns its FFTW plans, the eigen-image spectra of every pyramid level and every per-frame
// buffer, all made at construction for one frame size, so a frame allocates nothing.
// Not thread-safe: one detector per thread (it runs its own worker threads inside detect()).
// Move-only.
class SubspaceDetector {
 public:
  // Options must validate (asserted). The model must validate.
  SubspaceDetector(const EigenModel& model, cv::Size frame_size, DetectorOptions options = {});
  ~SubspaceDetector();
  SubspaceDetector(SubspaceDetector&&) noexcept;
  SubspaceDetector& operator=(SubspaceDetector&&) noexcept;
  SubspaceDetector(const SubspaceDetector&) = delete;
  SubspaceDetector& operator=(const SubspaceDetector&) = delete;

  // Detections in a CV_8UC1 frame of the constructed size (asserted), strongest first, after
  // NMS (on the object boxes) across levels.
  std::vector<Detection> detect(const cv::Mat& gray);

  // Number of pyramid levels actually searched (levels smaller than the template are skipped;
  // with transposed_too each scale counts twice: plain levels first).
  int levels() const;
  double level_scale(int level) const;  // actual scale (level width / frame width)
  bool level_transposed(int level) const;
  // R over the valid positions of the last frame at a level: CV_32F, (H_l − r + 1) × (W_l − s + 1),
  // element (y, x) is the window with top-left pixel (x, y) of that level's image.
  const cv::Mat& score_map(int level) const;
  // The level image of the last frame (CV_8UC1, resized and/or transposed frame).
  const cv::Mat& level_image(int level) const;
  cv::Size frame_size() const;
  const DetectorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Bytes a detector for this model, frame size and options holds (spectra, buffers, plans
// excluded), so that callers can refuse frames that would not fit.
size_t detector_memory_bytes(const EigenModel& model, cv::Size frame_size,
                             const DetectorOptions& options);

// The training template most like the patch whose top-left pixel is (x, y) in a CV_8UC1 image,
// in the subspace: the patch normalised as the templates were (p̂), a = Uᵀp̂, c_l = Uᵀt_l the
// stored coefficients; templates ranked by the cosine aᵀc_l / (‖a‖‖c_l‖) of the two projections
// (a template pasted as it is returns itself), and ncc = aᵀc_l of the best, the normalised
// correlation NCC(p̂, t_l) approximated in the subspace (exact when t_l lies in it).
// index −1 for a flat patch.
struct TemplateMatch {
  int index = -1;
  double ncc = 0;  // aᵀc_l of the best template
};
TemplateMatch nearest_template(const EigenModel& model, const cv::Mat& gray, int x, int y);

// Greedy non-maximum suppression: strongest first, drop any detection whose IoU with a kept
// one exceeds `iou`; at most max_keep kept.
std::vector<Detection> non_maximum_suppression(std::vector<Detection> detections, double iou,
                                               int max_keep);
// The same rule on boxes already sorted strongest first: the indices of those kept, in order
// (every detector's suppression goes through it). Two boxes that `distinct` says are different
// objects (it gets the weaker's index, then the stronger's) never suppress each other.
std::vector<size_t> greedy_suppression(
    const std::vector<cv::Rect2d>& boxes_strongest_first, double iou, int max_keep,
    const std::function<bool(size_t, size_t)>& distinct = nullptr);

double intersection_over_union(const cv::Rect2d& a, const cv::Rect2d& b);
cv::Point2d box_centre(const cv::Rect2d& box);

// The chapter's §3.1.3 target choice (ALGORITHMS.md §4.1): the detection whose window centre
// is nearest the centre of the image's lower edge (W/2, H − 1), ties to the larger R.
// nullopt when there are none.
std::optional<size_t> select_target(const std::vector<Detection>& detections, cv::Size image);

// The next FFT-friendly length ≥ n (only factors 2, 3, 5, 7).
int next_fft_size(int n);

}  // namespace osr::vision
