#include "scenarios/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace tabv::scenarios {
namespace {

/// llvmpipe reads LP_NUM_THREADS when OSMesa creates its screen, i.e. with the process's
/// first context; 0 renders in the calling thread (see the class comment). A value the user
/// set is kept (setenv with overwrite = 0), so LP_NUM_THREADS=2 still works for big pictures.
void configure_llvmpipe_once() {
  static std::once_flag once;
  std::call_once(once, [] { ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); });
}

void check_size(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("GlContext: size must be positive, got " + std::to_string(width) +
                                " x " + std::to_string(height));
}

}  // namespace

GlContext::GlContext(int width, int height) {
  check_size(width, height);
  configure_llvmpipe_once();
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context_ == nullptr) throw std::runtime_error("GlContext: OSMesaCreateContextExt failed");
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  bind();
  // State every user expects: depth testing on, no dithering (exact colours in pictures).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_DITHER);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

GlContext::~GlContext() {
  if (context_ == nullptr) return;
  // Unbind first, so no thread keeps a dangling current context a later one could alias.
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
}

void GlContext::bind() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("GlContext: OSMesaMakeCurrent failed for " + std::to_string(width_) +
                             " x " + std::to_string(height_));
}

void GlContext::make_current() {
  // The buffer only changes in resize(), which binds itself: checking the context suffices.
  if (OSMesaGetCurrentContext() != context_) bind();
}

void GlContext::resize(int width, int height) {
  check_size(width, height);
  width_ = width;
  height_ = height;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  bind();
}

void GlContext::ensure_size(int width, int height) {
  check_size(width, height);
  if (width <= width_ && height <= height_) {
    make_current();
    return;
  }
  resize(std::max(width, width_), std::max(height, height_));
}

void GlContext::check_rect(int width, int height) const {
  check_size(width, height);
  if (width > width_ || height > height_)
    throw std::invalid_argument("GlContext: frame " + std::to_string(width) + " x " +
                                std::to_string(height) + " exceeds the buffer " +
                                std::to_string(width_) + " x " + std::to_string(height_));
}

void GlContext::begin_frame(int width, int height, const float clear_rgba[4]) {
  check_rect(width, height);
  make_current();
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);  // clear only the frame's rectangle of a larger buffer
  glScissor(0, 0, width, height);
  glClearColor(clear_rgba[0], clear_rgba[1], clear_rgba[2], clear_rgba[3]);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void GlContext::begin_depth_frame(int width, int height) {
  check_rect(width, height);
  make_current();
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, width, height);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void GlContext::read_depth(int width, int height, std::vector<float>& out) {
  check_rect(width, height);
  make_current();
  out.resize(static_cast<std::size_t>(width) * height);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
}

void GlContext::read_rgba_top_down(int width, int height, std::vector<std::uint8_t>& out) {
  check_rect(width, height);
  make_current();
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  // Read straight into `out` and flip in place: a second frame-sized buffer costs more in
  // fresh-page faults than the copy itself (bench_picture).
  out.resize(row_bytes * height);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  // GL row 0 is the bottom of the picture; image files start at the top.
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(out.data() + row_bytes * top, out.data() + row_bytes * (top + 1),
                     out.data() + row_bytes * bottom);
}

}  // namespace tabv::scenarios
