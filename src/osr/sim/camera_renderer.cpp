#include "osr/sim/camera_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "osr/core/error.hpp"
#include "osr/sim/detail/appearance.hpp"
#include "osr/sim/ray_cast.hpp"

namespace osr::sim {
namespace {

constexpr int kTile = 16;  // px, screen tiles of the culling lists

// Per tile of the image, the primitives whose bounding sphere may cover it.
std::vector<std::vector<int>> tile_lists(const Scene& scene, const geometry::PinholeCamera& camera,
                                         const geometry::Transform& camera_from_world, int tiles_x,
                                         int tiles_y, const std::array<Eigen::Vector3d, 4>& sides) {
  std::vector<std::vector<int>> lists(static_cast<std::size_t>(tiles_x) * tiles_y);
  const auto& in = camera.intrinsics();
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const Eigen::Vector3d c = camera_from_world * p.bound_centre;
    const double r = p.bound_radius;
    // Outside the view frustum (behind the camera, or beyond a side plane): never seen.
    if (c.z() + r < 0) continue;
    bool outside = false;
    for (const Eigen::Vector3d& n : sides) outside = outside || n.dot(c) < -r;
    if (outside) continue;
    double umin = 0, umax = in.width - 1, vmin = 0, vmax = in.height - 1;
    bool whole = c.z() - r < 0.05;
    if (!whole) {
      umin = vmin = std::numeric_limits<double>::infinity();
      umax = vmax = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 8 && !whole; ++k) {
        const Eigen::Vector3d q =
            c + r * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        const geometry::Projection pr = camera.project_unbounded(q);
        if (!pr.ok()) {
          whole = true;
          break;
        }
        umin = std::min(umin, pr.pixel.x());
        umax = std::max(umax, pr.pixel.x());
        vmin = std::min(vmin, pr.pixel.y());
        vmax = std::max(vmax, pr.pixel.y());
      }
      if (whole) {
        umin = vmin = 0;
        umax = in.width - 1;
        vmax = in.height - 1;
      }
    }
    const int t0x = std::max(0, static_cast<int>(std::floor((umin - 2) / kTile)));
    const int t1x = std::min(tiles_x - 1, static_cast<int>(std::floor((umax + 2) / kTile)));
    const int t0y = std::max(0, static_cast<int>(std::floor((vmin - 2) / kTile)));
    const int t1y = std::min(tiles_y - 1, static_cast<int>(std::floor((vmax + 2) / kTile)));
    for (int ty = t0y; ty <= t1y; ++ty)
      for (int tx = t0x; tx <= t1x; ++tx)
        lists[static_cast<std::size_t>(ty) * tiles_x + tx].push_back(static_cast<int>(i));
  }
  return lists;
}

template <typename F>
void parallel_rows(int rows, int threads, F&& body) {
  if (threads <= 1) {
    for (int v = 0; v < rows; ++v) body(v);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int v = t; v < rows; v += threads) body(v);
    });
  for (auto& th : pool) th.join();
}

constexpr int kLut = 4096;  // steps of the linear signal in the gamma table

// The exposure of a frame: options.exposure, or (0) auto_exposure of the lighting × the bias.
double frame_exposure(const CameraOptions& options, const Lighting& lighting) {
  return options.exposure > 0 ? options.exposure : auto_exposure(lighting) * options.exposure_bias;
}

// Casts each pixel's ray (`rays`: camera frame, NaN where the pixel has none) into the scene
// and writes its linear radiance × exposure (BGR, into the CV_32FC3 `linear`) and the primitive
// it hit (into the CV_32S `primitive`, kNoPrimitive without a ray); `lists` are tile_lists'.
void trace_pixels(const Scene& scene, const std::vector<Eigen::Vector3f>& rays,
                  const geometry::Transform& world_from_camera,
                  const std::vector<std::vector<int>>& lists, int tiles_x, double exposure,
                  const CameraOptions& options, cv::Mat& linear, cv::Mat& primitive) {
  const int w = linear.cols;
  const detail::ShadowGrid grid(scene);
  const Eigen::Matrix3d rot = world_from_camera.linear();
  const Eigen::Vector3d origin = world_from_camera.translation();
  parallel_rows(linear.rows, options.threads, [&](int v) {
    auto* lin = linear.ptr<cv::Vec3f>(v);
    auto* ids = primitive.ptr<int>(v);
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f& rc = rays[static_cast<std::size_t>(v) * w + u];
      if (!rc.allFinite()) {
        lin[u] = {0, 0, 0};
        ids[u] = kNoPrimitive;
        continue;
      }
      const Ray ray{origin, (rot * rc.cast<double>()).normalized()};
      const auto& cands = lists[static_cast<std::size_t>(v / kTile) * tiles_x + u / kTile];
      const Hit hit = cast_ray(scene, ray, 1e3, cands, true);
      ids[u] = hit.primitive;
      const Eigen::Vector3f c =
          detail::shade(scene, ray, hit, &grid, options.shadows) * static_cast<float>(exposure);
      lin[u] = {c.z(), c.y(), c.x()};  // BGR
    }
  });
}

// 8-bit values of the linear signal i/kLut, i = 0 … kLut, after the gamma curve.
std::vector<std::uint8_t> gamma_table(double gamma) {
  std::vector<std::uint8_t> lut(kLut + 1);
  for (int i = 0; i <= kLut; ++i)
    lut[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(
        std::lround(255.0 * std::pow(static_cast<double>(i) / kLut, 1.0 / gamma)));
  return lut;
}

// The sensor's 8-bit BGR image of the linear signal: shot + read noise (hashed from
// `noise_seed` and the pixel, so any thread order gives the same image), clipping
// (saturation), gamma.
cv::Mat sensor_readout(const cv::Mat& linear, const CameraOptions& options,
                       std::uint64_t noise_seed) {
  const int w = linear.cols, h = linear.rows;
  const std::vector<std::uint8_t> lut = gamma_table(options.gamma);
  cv::Mat bgr(h, w, CV_8UC3);
  const float read = static_cast<float>(options.read_noise),
              shot = static_cast<float>(options.shot_noise);
  const std::uint64_t frame_key = detail::mix64(noise_seed);
  parallel_rows(h, options.threads, [&](int v) {
    const auto* lin = linear.ptr<cv::Vec3f>(v);
    auto* dst = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < w; ++u) {
      for (int ch = 0; ch < 3; ++ch) {
        const float s = std::max(lin[u][ch], 0.0f);
        const std::uint64_t key = frame_key ^ (static_cast<std::uint64_t>(v * w + u) * 3 + ch);
        const float sigma = std::sqrt(read * read + shot * shot * std::min(s, 1.0f));
        const float x =
            std::clamp(s + sigma * detail::hash_gaussian(detail::mix64(key)), 0.0f, 1.0f);
        dst[u][ch] = lut[static_cast<std::size_t>(x * kLut + 0.5f)];
      }
    }
  });
  return bgr;
}

}  // namespace

std::string CameraOptions::validate() const {
  if (!(exposure >= 0) || !(exposure_bias > 0)) return "exposure must be >= 0, exposure_bias > 0";
  if (!(read_noise >= 0) || !(shot_noise >= 0)) return "noise levels must be >= 0";
  if (!(gamma > 0)) return "gamma must be > 0";
  if (!(blur_sigma >= 0)) return "blur_sigma must be >= 0";
  if (threads < 1 || threads > 64) return "threads must be in 1..64";
  return {};
}

double auto_exposure(const Lighting& lighting) {
  const double direct = lighting.sun * std::max(lighting.to_sun.z(), 0.0) + lighting.sky;
  // Sunlit ground of albedo 0.35 at ≈ 0.45 of full scale (DN ≈ 175); white surfaces in sun
  // (albedo > 0.8) and highlights saturate.
  return lighting.sun > 0 ? 1.0 / (0.8 * direct) : 1.0 / (0.85 * direct);
}

CameraRenderer::CameraRenderer(const geometry::CameraIntrinsics& intrinsics,
                               const CameraOptions& options)
    : intrinsics_(intrinsics), options_(options) {
  require_valid(options, "CameraRenderer");
  const geometry::PinholeCamera camera(intrinsics);
  rays_.resize(static_cast<std::size_t>(intrinsics.width) * intrinsics.height);
  for (int v = 0; v < intrinsics.height; ++v)
    for (int u = 0; u < intrinsics.width; ++u) {
      const auto ray = camera.back_project(Eigen::Vector2d(u, v));
      rays_[static_cast<std::size_t>(v) * intrinsics.width + u] =
          ray ? Eigen::Vector3f(ray->cast<float>())
              : Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    }
  // The frustum's side planes through the camera centre, from rays a little outside the image
  // corners (lens distortion bends the edges between them), normals pointing inward.
  const double w = intrinsics.width, h = intrinsics.height;
  const double mx = 0.08 * w, my = 0.08 * h;
  const Eigen::Vector2d corners[4] = {{-mx, -my}, {w + mx, -my}, {w + mx, h + my}, {-mx, h + my}};
  std::array<Eigen::Vector3d, 4> rays;
  bool ok = true;
  for (int i = 0; i < 4; ++i) {
    const auto r = camera.back_project(corners[i]);
    ok = ok && r.has_value();
    if (r) rays[static_cast<std::size_t>(i)] = *r;
  }
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // no culling when a corner has no ray
    if (ok) {
      n = rays[static_cast<std::size_t>(i)]
              .cross(rays[static_cast<std::size_t>((i + 1) % 4)])
              .normalized();
      if (n.z() < 0) n = -n;  // the optical axis lies inside
    }
    side_planes_[static_cast<std::size_t>(i)] = n;
  }
}

RenderedImage CameraRenderer::render(const Scene& scene,
                                     const geometry::Transform& world_from_camera,
                                     std::uint64_t noise_seed) const {
  const int w = intrinsics_.width, h = intrinsics_.height;
  const geometry::PinholeCamera camera(intrinsics_);
  const int tiles_x = (w + kTile - 1) / kTile, tiles_y = (h + kTile - 1) / kTile;
  const auto lists =
      tile_lists(scene, camera, world_from_camera.inverse(), tiles_x, tiles_y, side_planes_);
  const double exposure = frame_exposure(options_, scene.lighting);
  cv::Mat linear(h, w, CV_32FC3);
  RenderedImage out;
  out.primitive.create(h, w, CV_32S);
  trace_pixels(scene, rays_, world_from_camera, lists, tiles_x, exposure, options_, linear,
               out.primitive);
  if (options_.blur_sigma > 0)
    cv::GaussianBlur(linear, linear, cv::Size(3, 3), options_.blur_sigma);
  // Sensor: shot + read noise on the linear signal, clipping (saturation), gamma, 8 bits.
  out.bgr = sensor_readout(linear, options_, noise_seed);
  return out;
}

StereoRenderer::StereoRenderer(const geometry::HeadGeometry& head, const CameraOptions& options)
    : head_(head), left_(head.left_intrinsics, options), right_(head.right_intrinsics, options) {}

StereoImages StereoRenderer::render(const Scene& scene, const geometry::Transform& world_from_robot,
                                    const geometry::MotorAngles& angles,
                                    std::uint64_t noise_seed) const {
  StereoImages out;
  out.left =
      left_.render(scene, world_from_robot * head_.robot_from_left_camera(angles), noise_seed);
  out.right = right_.render(scene, world_from_robot * head_.robot_from_right_camera(angles),
                            detail::mix64(noise_seed + 1));
  return out;
}

StereoImages render_stereo(const Scene& scene, const geometry::HeadGeometry& head,
                           const geometry::Transform& world_from_robot,
                           const geometry::MotorAngles& angles, const CameraOptions& options,
                           std::uint64_t noise_seed) {
  return StereoRenderer(head, options).render(scene, world_from_robot, angles, noise_seed);
}

}  // namespace osr::sim
