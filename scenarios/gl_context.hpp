#pragma once
// An offscreen OpenGL context on OSMesa (llvmpipe): no display, no GPU. The one place that
// creates GL contexts; the scene drawing (scenarios/gl_scene), the GL depth sensor
// (vehicle/gl_depth_engine) and the pictures (harness/render) all draw into one of these.
// GL headers stay in the .cpp files (../shared/notes/dependencies.md, "OSMesa").

#include <cstdint>
#include <vector>

struct osmesa_context;  // OSMesaContext is `osmesa_context*` (GL/osmesa.h)

namespace tabv::scenarios {

/// RAII owner of one OSMesa context and the RGBA8 colour buffer it renders into, with a
/// 24-bit depth buffer (OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL): GL 4.5
/// compatibility profile, fixed-function GL available).
///
/// Rendering happens in the calling thread: before the first context of the process, the
/// constructor sets LP_NUM_THREADS=0 unless the environment already sets it. llvmpipe then
/// rasterises in the thread that calls GL instead of handing tiles to its own worker
/// threads, which is the fastest for the small sensor frames (a 56 x 38 depth frame in
/// ~50 us; waking workers costs more than the frame) and keeps a sweep's worker processes
/// from oversubscribing the cores (../shared/notes/dependencies.md, "One depth frame").
///
/// A context is current per thread: use one context from one thread at a time; call
/// make_current() before issuing GL calls (GlScene and the engines do it for you).
/// Not copyable or movable (GL objects refer to it).
class GlContext {
 public:
  /// A context with a width x height pixel buffer, made current on the calling thread.
  /// Throws std::invalid_argument for a non-positive size (the value named) and
  /// std::runtime_error if OSMesa cannot create or bind the context.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  GlContext(GlContext&&) = delete;
  GlContext& operator=(GlContext&&) = delete;

  /// Binds this context and its buffer to the calling thread (a no-op when it already is).
  void make_current();

  /// Reallocates the buffers to width x height and binds them (contents undefined).
  /// GL objects (buffers, display lists) survive. Throws as the constructor.
  void resize(int width, int height);

  /// Grows the buffers to at least width x height (never shrinks), then binds them.
  void ensure_size(int width, int height);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

  /// Starts a frame in the lower-left width x height pixels: binds the context, sets the
  /// viewport and scissor to that rectangle and clears colour (to rgba, 0..1) and depth (to 1).
  /// Throws std::invalid_argument if the rectangle exceeds the buffer.
  void begin_frame(int width, int height, const float clear_rgba[4]);

  /// Same, clearing only the depth buffer (the depth sensor never looks at colour).
  void begin_depth_frame(int width, int height);

  /// Reads the window depth values in [0, 1] of the lower-left width x height pixels into
  /// `out` (resized), GL order: row 0 is the BOTTOM row. Waits for rendering to finish.
  void read_depth(int width, int height, std::vector<float>& out);

  /// Reads RGBA8 of the lower-left width x height pixels into `out` (resized), row 0 at the
  /// TOP (image order, ready for a PNG writer). Waits for rendering to finish.
  void read_rgba_top_down(int width, int height, std::vector<std::uint8_t>& out);

 private:
  void bind();  // OSMesaMakeCurrent with the current buffer; throws on failure
  void check_rect(int width, int height) const;

  osmesa_context* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  // width_ * height_ * 4 bytes, bottom row first
};

}  // namespace tabv::scenarios
