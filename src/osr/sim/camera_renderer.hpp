#pragma once
// The head's cameras, rendered by ray casting: pixel (u, v) shows what lies along
// geometry::PinholeCamera::back_project((u, v)) — the same camera model (Eq. 8–10, with lens
// distortion) that `osr project` uses — from the camera's pose H^w_c = H^w_r H^r_l H^l_c.
// Radiometry: sun and sky light with hard shadows, specular and see-through PET, an exposure
// that lets bright surfaces saturate in sun, optical blur, and shot + read noise.

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/geometry/head_geometry.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {

struct CameraOptions {
  double exposure = 0.0;       // linear radiance → fraction of full scale; 0: automatic
  double exposure_bias = 1.0;  // multiplies the automatic exposure (>1 brighter)
  double read_noise = 0.006;  // σ of the additive sensor noise, fraction of full scale (≈1.5 DN)
  double shot_noise = 0.012;  // σ = shot_noise·√signal, fraction of full scale
  double gamma = 2.2;         // output encoding: value^(1/gamma)
  double blur_sigma = 0.6;    // px, Gaussian optical blur (0: none)
  bool shadows = true;        // cast sun shadows
  int threads = 2;            // render threads (≥ 1)
  std::string validate() const;
};

struct RenderedImage {
  cv::Mat bgr;        // CV_8UC3, the camera's image
  cv::Mat primitive;  // CV_32S, what the pixel's primary ray hit: a Scene::primitives index,
                      // kGroundPrimitive, or kNoPrimitive (sky / no ray)
};

// The exposure CameraOptions uses when exposure is 0: mid-grey ground in direct light.
double auto_exposure(const Lighting& lighting);

// Renders one camera. Precomputes the ray of every pixel from the intrinsics once.
class CameraRenderer {
 public:
  CameraRenderer(const geometry::CameraIntrinsics& intrinsics, const CameraOptions& options);

  // `world_from_camera`: the camera's optical frame in Σw. `noise_seed` makes the sensor noise
  // of this frame (same seed, same bytes).
  RenderedImage render(const Scene& scene, const geometry::Transform& world_from_camera,
                       std::uint64_t noise_seed) const;

  const geometry::CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  geometry::CameraIntrinsics intrinsics_;
  CameraOptions options_;
  std::vector<Eigen::Vector3f> rays_;  // camera frame, unit; NaN where back-projection fails
  std::array<Eigen::Vector3d, 4> side_planes_;  // frustum side planes, inward unit normals
};

struct StereoImages {
  RenderedImage left, right;
};

// Both cameras of `head` at motor angles `angles`, the robot at `world_from_robot`.
class StereoRenderer {
 public:
  StereoRenderer(const geometry::HeadGeometry& head, const CameraOptions& options);
  StereoImages render(const Scene& scene, const geometry::Transform& world_from_robot,
                      const geometry::MotorAngles& angles, std::uint64_t noise_seed) const;

 private:
  geometry::HeadGeometry head_;
  CameraRenderer left_, right_;
};

// One-shot convenience (builds the renderers each call).
StereoImages render_stereo(const Scene& scene, const geometry::HeadGeometry& head,
                           const geometry::Transform& world_from_robot,
                           const geometry::MotorAngles& angles, const CameraOptions& options,
                           std::uint64_t noise_seed);

}  // namespace osr::sim
