#pragma once
// The eigenspace model of the chapter's §3.1.1 (ALGORITHMS.md §3.2): the K+1 eigen-images
// U = (u_0, u_1 … u_K) of Eq. 16 learnt from L templates of r×s pixels, with everything the
// training measured about them (singular values, cumulative proportions, the templates' own
// coefficients, for the §3.2 / §12.1 check).
//
// Normalisation (the one detection applies to a patch): every template is resized to
// width×height, made zero-mean and scaled to unit norm. With the templates zero-mean, every
// u_i is zero-mean too, so u_iᵀp does not change with the brightness offset of a patch.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace osr::vision {

// How templates and patches are normalised before the dot products (stored in the model file).
enum class Normalisation : int {
  kZeroMeanUnitNorm = 1,  // t ← (t − mean t) / ‖t − mean t‖
};

struct EigenModel {
  int width = 150;    // s: template width, pixels (the long axis of a lying bottle)
  int height = 110;   // r: template height, pixels
  int k = 0;          // K: eigen-images u_1 … u_K kept beside u_0
  int templates = 0;  // L: templates the model was trained on
  Normalisation normalisation = Normalisation::kZeroMeanUnitNorm;
  // (K+1) rows of width·height floats, scan-line order: row 0 is u_0 (the mean direction
  // orthogonal to u_1 … u_K, Eq. 12–13), rows 1 … K are u_1 … u_K (Eq. 14). Orthonormal.
  std::vector<float> basis;
  // d_1 ≥ d_2 ≥ … ≥ d_rank: the singular values of the centred Q (Eq. 11), rank of them.
  std::vector<double> singular_values;
  // cumulative_d[K−1] = μ(K) of Eq. 15 (sums of d, the chapter's form);
  // cumulative_energy[K−1] = the same with d² (the share of Q's energy), K = 1 … rank.
  std::vector<double> cumulative_d;
  std::vector<double> cumulative_energy;
  // L rows of K+1 floats: u_iᵀ t_l of each normalised training template (row-major).
  std::vector<float> template_coefficients;
  // L rows of (x, y, w, h) in template pixels: where the object lies in each template (its
  // pixels brighter than the black background of the simulator's and the chapter's templates;
  // the whole window for photo crops). Detection reports the box of the nearest template.
  std::vector<float> template_boxes;

  int pixels() const { return width * height; }  // N = r·s
  int rank() const { return static_cast<int>(singular_values.size()); }
  const float* eigen_image(int i) const { return basis.data() + static_cast<size_t>(i) * pixels(); }
  // Empty when the sizes and contents are consistent, else what is wrong.
  std::string validate() const;
};

struct TrainingOptions {
  int width = 150;          // s: template width after resizing, pixels
  int height = 110;         // r: template height after resizing, pixels
  int k = 20;               // K: eigen-images beside u_0 (the chapter's 20)
  double cumulative = 0.0;  // if > 0: choose the smallest K with μ(K) ≥ this (Eq. 15, d)
  std::string validate() const;
};

struct TrainingResult {
  std::optional<EigenModel> model;  // set on success
  std::string error;                // why not, when model is empty
  bool k_clamped = false;           // K asked for exceeded the rank of Q and was lowered
};

// Trains on grayscale (CV_8UC1) templates of any size: resize (INTER_AREA), normalise, form the
// centred Q (Eq. 11), take its SVD by the snapshot method (eigen-decomposition of QᵀQ, never
// the N×N matrix), keep K, build u_0 (Eq. 12–13) and U (Eq. 16). Fails (with a reason) on no
// templates, a template that is not CV_8UC1, or a flat template (no zero-mean content); bad
// options throw osr::InvalidOptions.
// object_boxes: where the object lies in each template, in that template's own pixels (one per
// template); empty: found by template_object_box (the black-background templates).
TrainingResult train_eigen_model(const std::vector<cv::Mat>& templates,
                                 const TrainingOptions& options,
                                 const std::vector<cv::Rect2f>& object_boxes = {});

// A template as detection sees it: resized to the model's size, zero-mean, unit norm; CV_64F
// width×height. Empty Mat when the template is flat.
cv::Mat normalise_template(const cv::Mat& gray, int width, int height);

// The object's extent in a template resized to width×height: the bounding box of the pixels
// brighter than `background_level` (the whole window when there are none, or no background).
cv::Rect2f template_object_box(const cv::Mat& gray, int width, int height,
                               int background_level = 8);

// The §3.2 check: each training template's own score R = Σ c_i² (its coefficients; templates
// are unit norm), with u_0 (i = 0 … K) or without it (i = 1 … K).
std::vector<double> template_self_scores(const EigenModel& model, bool with_u0);

// Summary of a set of scores against a threshold.
struct ScoreSummary {
  double min = 0, p10 = 0, median = 0, mean = 0, p90 = 0, max = 0;
  double fraction_at_or_above = 0;  // share of scores ≥ the threshold
};
ScoreSummary summarise_scores(std::vector<double> scores, double threshold);

// The best reconstruction of a (normalised) template from the model: Σ_{i=0..K} (u_iᵀt) u_i,
// as a CV_64F width×height image.
cv::Mat reconstruct(const EigenModel& model, const cv::Mat& normalised_template);

}  // namespace osr::vision
