#include "harness/render.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_set>
#include <variant>

#include "harness/atomic_file.hpp"
#include "harness/cutaway.hpp"
#include "scenarios/gl_context.hpp"

namespace tabv::harness {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Interleaved vertex of the client-side arrays of the voxel, polyline and marker layers.
struct ColouredVertex {
  float xyz[3];
  std::uint8_t rgba[4];
};

std::uint8_t to_byte(float v) {
  // Rounded to nearest (v is clamped, so + 0.5 and truncation is that rounding).
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

ColouredVertex vertex(const Eigen::Vector3d& p, const Rgba& c, float shade = 1.0f) {
  return {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
          {to_byte(c.r * shade), to_byte(c.g * shade), to_byte(c.b * shade), to_byte(c.a)}};
}

const Rgba& colour_at(const std::vector<Rgba>& colours, std::size_t i) {
  return colours.size() == 1 ? colours[0] : colours[i];
}

void check_colours(const char* what, std::size_t colours, std::size_t items) {
  if (colours != 1 && colours != items)
    throw std::invalid_argument(std::string("Picture::") + what + ": " + std::to_string(colours) +
                                " colours for " + std::to_string(items) +
                                " items (expected 1 or one each)");
}

struct SceneLayer {
  std::unique_ptr<scenarios::GlScene> scene;
  scenarios::SceneDrawOptions draw;
};
struct TriangleLayer {  // voxel boxes
  std::vector<ColouredVertex> vertices;
};
struct PolylineLayer {
  std::vector<ColouredVertex> vertices;
  float width_px;
};
struct MarkerLayer {
  std::vector<ColouredVertex> vertices;
  float size_px;
  bool on_top;
};
using Layer = std::variant<SceneLayer, TriangleLayer, PolylineLayer, MarkerLayer>;

void load_matrices(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view.data());
}

void draw_arrays(GLenum mode, const std::vector<ColouredVertex>& v) {
  if (v.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(ColouredVertex), v.data()->xyz);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ColouredVertex), v.data()->rgba);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_markers(const MarkerLayer& m) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_POINT_SMOOTH);  // round, antialiased points
  if (m.on_top) glDisable(GL_DEPTH_TEST);
  // The outline: the same points, larger, in a dark colour, then the markers over them.
  std::vector<ColouredVertex> outline = m.vertices;
  for (auto& v : outline) v.rgba[0] = v.rgba[1] = v.rgba[2] = 30;
  glPointSize(m.size_px + 4.0f);
  draw_arrays(GL_POINTS, outline);
  glDepthFunc(GL_LEQUAL);  // the marker exactly over its outline
  glPointSize(m.size_px);
  draw_arrays(GL_POINTS, m.vertices);
  glDepthFunc(GL_LESS);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_BLEND);
}

void draw_polyline(const PolylineLayer& p) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_LINE_SMOOTH);
  glLineWidth(p.width_px);
  draw_arrays(GL_LINE_STRIP, p.vertices);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_BLEND);
}

/// Pictures draw into pooled contexts. Creating an OSMesa context and compiling the
/// fixed-function shaders of a picture's states costs several times the drawing itself
/// (build/bench_picture), so a context goes back to the pool with its compiled variants when
/// its Picture is destroyed. The pool lives as long as the process and is never destroyed:
/// no GL call runs during static destruction, after Mesa's own exit handlers. A sweep's worker
/// process (harness/run_worker) draws every run's picture in the same warm context.
class ContextPool {
 public:
  static ContextPool& instance() {
    static auto* pool = new ContextPool;  // never destroyed (see above)
    return *pool;
  }

  std::unique_ptr<scenarios::GlContext> acquire(int width, int height) {
    std::unique_ptr<scenarios::GlContext> context;
    {
      const std::lock_guard lock(mutex_);
      if (!free_.empty()) {
        context = std::move(free_.back());
        free_.pop_back();
      }
    }
    if (!context) return std::make_unique<scenarios::GlContext>(width, height);
    context->ensure_size(width, height);
    return context;
  }

  void release(std::unique_ptr<scenarios::GlContext> context) {
    const std::lock_guard lock(mutex_);
    if (free_.size() < kKeep) free_.push_back(std::move(context));
  }

 private:
  static constexpr std::size_t kKeep = 2;  // pictures drawn at once by one process, at most
  std::mutex mutex_;
  std::vector<std::unique_ptr<scenarios::GlContext>> free_;
};

}  // namespace

struct Picture::Layers {
  explicit Layers(int width, int height)
      : context(ContextPool::instance().acquire(width, height)) {}
  ~Layers() {
    layers.clear();  // the GlScenes' buffers go before their context returns to the pool
    ContextPool::instance().release(std::move(context));
  }
  std::unique_ptr<scenarios::GlContext> context;
  std::vector<Layer> layers;
  std::optional<Camera> camera;
};

Rgba modality_colour(vehicle::Modality modality) {
  return modality == vehicle::Modality::kAerial ? Rgba{0.16f, 0.42f, 0.90f, 1.0f}
                                                : Rgba{0.13f, 0.68f, 0.30f, 1.0f};
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * eye;
  return m.cast<float>();
}

Eigen::Matrix4f Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(fov_y_deg * kDegToRad / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

Camera fit_three_quarter(const Eigen::AlignedBox3d& box, double aspect,
                         const ThreeQuarterView& view) {
  if (box.isEmpty()) throw std::invalid_argument("fit_three_quarter: empty box");
  if (!(view.margin >= 1.0))
    throw std::invalid_argument("fit_three_quarter: margin " + std::to_string(view.margin) +
                                " < 1");
  const double az = view.azimuth_deg * kDegToRad;
  const double el = view.elevation_deg * kDegToRad;
  const Eigen::Vector3d back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                             std::sin(el));
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d right = (-back).cross(up).normalized();
  const Eigen::Vector3d cam_up = right.cross(-back);
  const double tan_v = std::tan(view.fov_y_deg * kDegToRad / 2.0) / view.margin;
  const double tan_h = tan_v * aspect;
  Camera cam;
  cam.target = box.center();
  cam.fov_y_deg = view.fov_y_deg;
  // A corner q (relative to the target) lies at depth dist - q.back in front of the eye; it is
  // inside the picture when |q.right| <= tan_h * depth and |q.up| <= tan_v * depth.
  double dist = 1e-3;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q =
        box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - cam.target;
    dist = std::max({dist, std::abs(q.dot(right)) / tan_h + q.dot(back),
                     std::abs(q.dot(cam_up)) / tan_v + q.dot(back)});
  }
  const double radius = box.sizes().norm() / 2.0;
  cam.eye = cam.target + dist * back;
  cam.near_m = std::max(0.05, (dist - radius) * 0.5);
  cam.far_m = dist + 2.0 * radius + 1.0;
  return cam;
}

Picture::Picture(PictureOptions options) : options_(options) {
  if (options_.width <= 0 || options_.height <= 0)
    throw std::invalid_argument("Picture: size must be positive, got " +
                                std::to_string(options_.width) + " x " +
                                std::to_string(options_.height));
  layers_ = std::make_unique<Layers>(options_.width, options_.height);
}

Picture::~Picture() = default;

void Picture::add_scene(const scenarios::TriangleMesh& mesh,
                        const scenarios::SceneDrawOptions& draw) {
  layers_->layers.emplace_back(
      SceneLayer{std::make_unique<scenarios::GlScene>(*layers_->context, mesh), draw});
}

void Picture::add_voxels(const std::vector<Eigen::Vector3d>& centres, double edge_m,
                         const std::vector<Rgba>& colours) {
  if (!(edge_m > 0.0))
    throw std::invalid_argument("Picture::add_voxels: edge_m " + std::to_string(edge_m) + " <= 0");
  check_colours("add_voxels", colours.size(), centres.size());
  TriangleLayer layer;
  if (centres.empty()) return;
  // Integer cell coordinates relative to the first centre, so any grid offset works; a
  // neighbour's key is the cell's plus one step along an axis.
  const Eigen::Vector3d origin = centres.front();
  constexpr int kBits = 21;
  constexpr std::int64_t kBias = std::int64_t{1} << (kBits - 1);
  const auto key = [](const Eigen::Vector3i& k) {
    return (k.x() + kBias) << (2 * kBits) | (k.y() + kBias) << kBits | (k.z() + kBias);
  };
  std::vector<Eigen::Vector3i> cells(centres.size());
  std::unordered_set<std::int64_t> occupied;
  occupied.reserve(centres.size() * 2);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Vector3d k = ((centres[i] - origin) / edge_m).array().round();
    cells[i] = k.cast<int>();
    occupied.insert(key(cells[i]));
  }
  // Per face: its axis, sign, and a fixed shade (top brightest) so cubes read as solids.
  constexpr float kShade[3][2] = {{0.72f, 0.84f}, {0.66f, 0.78f}, {0.50f, 1.0f}};
  const double h = edge_m / 2.0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Eigen::Vector3d& c = centres[i];
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[axis] = side ? 1.0 : -1.0;
        Eigen::Vector3i neighbour = cells[i];
        neighbour[axis] += side ? 1 : -1;
        if (occupied.count(key(neighbour))) continue;  // hidden between two cubes
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        Eigen::Vector3d corner[4];
        for (int k = 0; k < 4; ++k) {
          corner[k] = c + n * h;
          corner[k][u] += ((k == 1 || k == 2) ? h : -h);
          corner[k][v] += (k >= 2 ? h : -h);
        }
        ColouredVertex face = vertex(corner[0], colour_at(colours, i), kShade[axis][side]);
        for (int k : {0, 1, 2, 0, 2, 3}) {
          for (int d = 0; d < 3; ++d) face.xyz[d] = static_cast<float>(corner[k][d]);
          layer.vertices.push_back(face);
        }
      }
  }
  layers_->layers.emplace_back(std::move(layer));
}

void Picture::add_polyline(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Rgba>& colours, float width_px) {
  check_colours("add_polyline", colours.size(), points.size());
  PolylineLayer layer{{}, width_px};
  for (std::size_t i = 0; i < points.size(); ++i)
    layer.vertices.push_back(vertex(points[i], colour_at(colours, i)));
  layers_->layers.emplace_back(std::move(layer));
}

void Picture::add_markers(const std::vector<Eigen::Vector3d>& points, Rgba colour, float size_px,
                          bool on_top) {
  MarkerLayer layer{{}, size_px, on_top};
  for (const auto& p : points) layer.vertices.push_back(vertex(p, colour));
  layers_->layers.emplace_back(std::move(layer));
}

void Picture::set_camera(const Camera& camera) { layers_->camera = camera; }

Camera Picture::camera() const {
  if (layers_->camera) return *layers_->camera;
  Eigen::AlignedBox3d scenes, all;
  for (const Layer& layer : layers_->layers) {
    if (const auto* s = std::get_if<SceneLayer>(&layer)) {
      Eigen::AlignedBox3d b = s->scene->bounds();
      if (b.isEmpty()) continue;
      b.max().z() = std::max(b.min().z(), std::min(b.max().z(), s->draw.cut_above_m));
      scenes.extend(b);
      continue;
    }
    std::visit(
        [&](const auto& l) {
          if constexpr (!std::is_same_v<std::decay_t<decltype(l)>, SceneLayer>)
            for (const auto& v : l.vertices) all.extend(Eigen::Vector3f(v.xyz).cast<double>());
        },
        layer);
  }
  Eigen::AlignedBox3d box = scenes.isEmpty() ? all : scenes;
  if (box.isEmpty())
    box = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  return fit_three_quarter(box, static_cast<double>(options_.width) / options_.height,
                           options_.view);
}

std::vector<std::uint8_t> Picture::render() {
  std::vector<std::uint8_t> pixels;
  render_into(pixels);
  return pixels;
}

void Picture::render_into(std::vector<std::uint8_t>& pixels) {
  const Camera cam = camera();
  const Eigen::Matrix4f view = cam.view();
  const Eigen::Matrix4f projection =
      cam.projection(static_cast<double>(options_.width) / options_.height);
  scenarios::GlContext& ctx = *layers_->context;
  const Rgba& bg = options_.background;
  const float clear[4] = {bg.r, bg.g, bg.b, 1.0f};
  ctx.begin_frame(options_.width, options_.height, clear);
  glDisable(GL_LIGHTING);
  // Opaque layers in order; markers drawn over everything wait until the end.
  for (const Layer& layer : layers_->layers) {
    if (const auto* s = std::get_if<SceneLayer>(&layer)) {
      s->scene->draw_opaque(view, projection, s->draw);
      continue;
    }
    load_matrices(view, projection);
    if (const auto* t = std::get_if<TriangleLayer>(&layer)) draw_arrays(GL_TRIANGLES, t->vertices);
    if (const auto* p = std::get_if<PolylineLayer>(&layer)) draw_polyline(*p);
    if (const auto* m = std::get_if<MarkerLayer>(&layer); m && !m->on_top) draw_markers(*m);
  }
  for (const Layer& layer : layers_->layers)
    if (const auto* s = std::get_if<SceneLayer>(&layer))
      s->scene->draw_translucent(view, projection, s->draw);
  load_matrices(view, projection);
  for (const Layer& layer : layers_->layers)
    if (const auto* m = std::get_if<MarkerLayer>(&layer); m && m->on_top) draw_markers(*m);
  ctx.read_rgba_top_down(options_.width, options_.height, pixels);
}

void Picture::write_png(const std::filesystem::path& path) {
  // Frame-sized buffers kept per thread: a fresh 3 MB buffer per picture costs ~3 ms of
  // page faults here (bench_picture), a fifth of the picture.
  thread_local std::vector<std::uint8_t> pixels;
  render_into(pixels);
  write_rgb_png(path, options_.width, options_.height, pixels);
}

void write_rgb_png(const std::filesystem::path& path, int width, int height,
                   const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 ||
      rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    throw std::invalid_argument("write_rgb_png: " + std::to_string(rgba.size()) + " bytes for " +
                                std::to_string(width) + " x " + std::to_string(height) +
                                " RGBA pixels");
  thread_local std::vector<std::uint8_t> rgb, encoded;  // reused (see Picture::write_png)
  rgb.resize(static_cast<std::size_t>(width) * height * 3);
  const std::uint8_t* in = rgba.data();
  std::uint8_t* out = rgb.data();
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i, in += 4, out += 3) {
    out[0] = in[0];
    out[1] = in[1];
    out[2] = in[2];
  }
  // libpng's simplified API: no setjmp, errors reported in image.message.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // Fast compression: a picture per run of a sweep; the default level took ~20 ms per
  // 1024 x 768 picture, and sizing the buffer by a first encode doubled it.
  image.flags = PNG_IMAGE_FLAG_FAST;
  png_alloc_size_t bytes = PNG_IMAGE_PNG_SIZE_MAX(image);
  if (encoded.size() < bytes) encoded.resize(bytes);  // never shrunk: no zeroing next time
  if (!png_image_write_to_memory(&image, encoded.data(), &bytes, 0, rgb.data(), 0, nullptr))
    throw std::runtime_error("write_rgb_png: " + std::string(image.message));
  write_file_atomically(path,
                        std::string_view(reinterpret_cast<const char*>(encoded.data()), bytes));
}

void render_scene_png(const scenarios::Scene& scene, const std::filesystem::path& path) {
  Picture picture;
  scenarios::SceneDrawOptions draw;
  const Cutaway cutaway = choose_cutaway(scene.mesh);
  draw.cut_above_m = cutaway.cut_above_m;
  draw.translucent_above_m = cutaway.translucent_above_m;
  draw.translucent_alpha = 0.22f;
  picture.add_scene(scene.mesh, draw);
  if (!scene.preset_path.empty())
    picture.add_polyline(scene.preset_path,
                         {modality_colour(scene.preset_aerial ? vehicle::Modality::kAerial
                                                              : vehicle::Modality::kTerrestrial)},
                         3.0f);
  picture.add_markers({scene.home + Eigen::Vector3d(0, 0, 0.05)}, {0.90f, 0.12f, 0.15f, 1.0f},
                      14.0f, /*on_top=*/true);
  picture.write_png(path);
}

}  // namespace tabv::harness
