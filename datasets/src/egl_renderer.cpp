// OpenGL ES 3 rasterisation through EGL, headless. Pixel model as the ray tracer's: OpenCV pixel (u, v)
// is sampled at its centre; window row r is image row v = r (the projection maps v down to y up).
#include <autoland/datasets/renderer.hpp>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cmath>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <stdexcept>
#include <string>

namespace autoland::datasets {

namespace {

const char* kVertex = R"(#version 300 es
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 nrm;
layout(location = 2) in ivec2 ids;
uniform mat3 Rt;
uniform vec3 t;
uniform vec4 proj;
uniform vec2 depth_map;
out vec3 pc;
flat out vec3 nw;
flat out ivec2 id;
void main() {
  vec3 p = Rt * (pos - t);
  pc = p;
  nw = nrm;
  id = ids;
  gl_Position = vec4(proj.x * p.x + proj.y * p.z, proj.z * p.y + proj.w * p.z, depth_map.x * p.z + depth_map.y, p.z);
}
)";

const char* kFragment = R"(#version 300 es
precision highp float;
precision highp int;
in vec3 pc;
flat in vec3 nw;
flat in ivec2 id;
uniform mat3 Rt;
uniform vec3 sun;
uniform vec3 palette[9];
layout(location = 0) out vec4 o_geom;
layout(location = 1) out ivec4 o_ids;
layout(location = 2) out vec4 o_rgb;
void main() {
  vec3 n_w = nw;
  vec3 n_c = Rt * n_w;
  if (dot(n_c, pc) > 0.0) { n_c = -n_c; n_w = -n_w; }
  o_geom = vec4(n_c, pc.z);
  o_ids = ivec4(id, 1, 0);
  int c = clamp(id.x, 0, 8);
  float shade = 0.35 + 0.65 * max(0.0, dot(n_w, sun));
  o_rgb = vec4(palette[c] * shade, 1.0);
}
)";

GLuint compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("EglRenderer: shader does not compile: ") + log);
  }
  return s;
}

}  // namespace

struct EglRenderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint program = 0, vao = 0, vbo_pos = 0, vbo_nrm = 0, vbo_ids = 0;
  GLuint fbo = 0, tex_geom = 0, tex_ids = 0, tex_rgb = 0, depth_rb = 0;
  int fb_w = 0, fb_h = 0;
  GLsizei vertex_count = 0;
  Eigen::Vector3f sun;
  std::mutex mutex;  // one render at a time

  // Every GL call runs on this one thread: GL contexts and the driver's thread state stay on it.
  std::thread thread;
  std::mutex queue_mutex;
  std::condition_variable queue_cv;
  std::function<void()> task;
  bool stop = false;
  std::exception_ptr error;

  void startThread() {
    thread = std::thread([this] {
      std::unique_lock<std::mutex> lock(queue_mutex);
      while (true) {
        queue_cv.wait(lock, [this] { return stop || task; });
        if (task) {
          try {
            task();
          } catch (...) {
            error = std::current_exception();
          }
          task = nullptr;
          queue_cv.notify_all();
          continue;
        }
        if (stop) break;
      }
      eglReleaseThread();
    });
  }
  // Runs f on the GL thread and waits; rethrows what it threw.
  void run(std::function<void()> f) {
    std::unique_lock<std::mutex> lock(queue_mutex);
    task = std::move(f);
    error = nullptr;
    queue_cv.notify_all();
    queue_cv.wait(lock, [this] { return !task; });
    if (error) std::rethrow_exception(error);
  }
  void stopThread() {
    {
      std::lock_guard<std::mutex> lock(queue_mutex);
      stop = true;
    }
    queue_cv.notify_all();
    if (thread.joinable()) thread.join();
  }

  void makeCurrent() const {
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      throw std::runtime_error("EglRenderer: eglMakeCurrent failed");
    }
  }
  void release() const { eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

  void framebuffer(int w, int h) {
    if (w == fb_w && h == fb_h) return;
    if (fbo) {
      glDeleteFramebuffers(1, &fbo);
      GLuint texs[3] = {tex_geom, tex_ids, tex_rgb};
      glDeleteTextures(3, texs);
      glDeleteRenderbuffers(1, &depth_rb);
    }
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto tex = [&](GLuint& id, GLenum internal, GLenum format, GLenum type, GLenum attachment) {
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, id, 0);
    };
    tex(tex_geom, GL_RGBA32F, GL_RGBA, GL_FLOAT, GL_COLOR_ATTACHMENT0);
    tex(tex_ids, GL_RGBA32I, GL_RGBA_INTEGER, GL_INT, GL_COLOR_ATTACHMENT1);
    tex(tex_rgb, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT2);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, bufs);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("EglRenderer: the float framebuffer is not supported here");
    }
    fb_w = w;
    fb_h = h;
  }
};

EglRenderer::EglRenderer(const scenes::Scene& scene, const LightSettings& light) : impl_(std::make_unique<Impl>()) {
  impl_->startThread();
  try {
    impl_->run([&] { setUp(scene, light); });
  } catch (...) {
    impl_->run([this] { tearDown(); });
    impl_->stopThread();
    throw;
  }
}

void EglRenderer::setUp(const scenes::Scene& scene, const LightSettings& light) {
  Impl& im = *impl_;
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display) im.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (im.display == EGL_NO_DISPLAY) im.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major = 0, minor = 0;
  if (im.display == EGL_NO_DISPLAY || !eglInitialize(im.display, &major, &minor)) {
    throw std::runtime_error("EglRenderer: no EGL display (install Mesa's libegl-mesa0 and libgl1-mesa-dri)");
  }
  const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  eglChooseConfig(im.display, attrs, &config, 1, &n);
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
  im.context = eglCreateContext(im.display, n > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attrs);
  if (im.context == EGL_NO_CONTEXT) throw std::runtime_error("EglRenderer: cannot create an OpenGL ES 3 context");
  im.makeCurrent();
  im.program = glCreateProgram();
  glAttachShader(im.program, compile(GL_VERTEX_SHADER, kVertex));
  glAttachShader(im.program, compile(GL_FRAGMENT_SHADER, kFragment));
  glLinkProgram(im.program);
  GLint ok = 0;
  glGetProgramiv(im.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("EglRenderer: shader program does not link");
  // A triangle soup with flat attributes: position, face normal (world), class and instance.
  std::vector<float> pos, nrm;
  std::vector<std::int32_t> ids;
  const std::size_t nt = scene.triangleCount();
  pos.reserve(nt * 9);
  nrm.reserve(nt * 9);
  ids.reserve(nt * 6);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = scene.triangles()[t];
    const Eigen::Vector3f a = scene.vertices()[tri[0]], b = scene.vertices()[tri[1]], c = scene.vertices()[tri[2]];
    Eigen::Vector3f nf = (b - a).cross(c - a);
    const float len = nf.norm();
    nf = len > 0 ? Eigen::Vector3f(nf / len) : Eigen::Vector3f::UnitZ();
    for (const Eigen::Vector3f* p : {&a, &b, &c}) {
      pos.insert(pos.end(), {p->x(), p->y(), p->z()});
      nrm.insert(nrm.end(), {nf.x(), nf.y(), nf.z()});
      ids.insert(ids.end(), {static_cast<std::int32_t>(scene.semantic()[t]), scene.instance()[t]});
    }
  }
  im.vertex_count = static_cast<GLsizei>(nt * 3);
  glGenVertexArrays(1, &im.vao);
  glBindVertexArray(im.vao);
  auto buffer = [](GLuint& id, const void* data, std::size_t bytes) {
    glGenBuffers(1, &id);
    glBindBuffer(GL_ARRAY_BUFFER, id);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  };
  buffer(im.vbo_pos, pos.data(), pos.size() * sizeof(float));
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  buffer(im.vbo_nrm, nrm.data(), nrm.size() * sizeof(float));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  buffer(im.vbo_ids, ids.data(), ids.size() * sizeof(std::int32_t));
  glVertexAttribIPointer(2, 2, GL_INT, 0, nullptr);
  glEnableVertexAttribArray(2);
  const double az = light.sun_azimuth_deg * M_PI / 180.0, el = light.sun_elevation_deg * M_PI / 180.0;
  im.sun = Eigen::Vector3f(static_cast<float>(std::cos(el) * std::cos(az)), static_cast<float>(std::cos(el) * std::sin(az)),
                           static_cast<float>(std::sin(el)));
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("EglRenderer: OpenGL error while uploading the scene");
  im.release();
}

EglRenderer::~EglRenderer() {
  try {
    impl_->run([this] { tearDown(); });
  } catch (...) {
  }
  impl_->stopThread();
}

void EglRenderer::tearDown() {
  Impl& im = *impl_;
  if (im.context != EGL_NO_CONTEXT) {
    if (eglMakeCurrent(im.display, EGL_NO_SURFACE, EGL_NO_SURFACE, im.context)) {
      GLuint bufs[3] = {im.vbo_pos, im.vbo_nrm, im.vbo_ids};
      glDeleteBuffers(3, bufs);
      glDeleteVertexArrays(1, &im.vao);
      glDeleteProgram(im.program);
    }
    im.release();
    eglDestroyContext(im.display, im.context);
  }
  im.context = EGL_NO_CONTEXT;
}

std::string EglRenderer::glRenderer() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::string r;
  impl_->run([&] {
    impl_->makeCurrent();
    r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    impl_->release();
  });
  return r;
}

void EglRenderer::render(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, FrameImages& out) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->run([&] { renderOnGlThread(cam, T_W_C, out); });
}

void EglRenderer::renderOnGlThread(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, FrameImages& out) const {
  Impl& im = *impl_;
  im.makeCurrent();
  const int w = cam.width, h = cam.height;
  im.framebuffer(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const float zero4[4] = {0, 0, 0, 0};
  const GLint ids_clear[4] = {static_cast<GLint>(SemanticClass::kSky), 0, 0, 0};
  const float one = 1.0f;
  glClearBufferfv(GL_COLOR, 0, zero4);
  glClearBufferiv(GL_COLOR, 1, ids_clear);
  const float sky[4] = {135.0f / 255, 190.0f / 255, 235.0f / 255, 1.0f};
  glClearBufferfv(GL_COLOR, 2, sky);
  glClearBufferfv(GL_DEPTH, 0, &one);
  glUseProgram(im.program);
  const Eigen::Matrix3f Rt = T_W_C.linear().transpose().cast<float>();
  const Eigen::Vector3f t = T_W_C.translation().cast<float>();
  glUniformMatrix3fv(glGetUniformLocation(im.program, "Rt"), 1, GL_FALSE, Rt.data());  // column-major, as Eigen
  glUniform3f(glGetUniformLocation(im.program, "t"), t.x(), t.y(), t.z());
  // x_ndc = 2 (fx x / z + cx + 0.5) / W - 1, y_ndc = 2 (fy y / z + cy + 0.5) / H - 1 (row v at window row v).
  glUniform4f(glGetUniformLocation(im.program, "proj"), static_cast<float>(2.0 * cam.fx / w),
              static_cast<float>(2.0 * (cam.cx + 0.5) / w - 1.0), static_cast<float>(2.0 * cam.fy / h),
              static_cast<float>(2.0 * (cam.cy + 0.5) / h - 1.0));
  const double n = 0.05, f = 5000.0;
  glUniform2f(glGetUniformLocation(im.program, "depth_map"), static_cast<float>((f + n) / (f - n)),
              static_cast<float>(-2.0 * f * n / (f - n)));
  glUniform3f(glGetUniformLocation(im.program, "sun"), im.sun.x(), im.sun.y(), im.sun.z());
  float palette[27];
  for (std::size_t c = 0; c < kClasses.size(); ++c) {
    for (int k = 0; k < 3; ++k) palette[3 * c + k] = kClasses[c].color[k] / 255.0f;
  }
  glUniform3fv(glGetUniformLocation(im.program, "palette"), 9, palette);
  glBindVertexArray(im.vao);
  glDrawArrays(GL_TRIANGLES, 0, im.vertex_count);

  cv::Mat geom(h, w, CV_32FC4), ids(h, w, CV_32SC4), rgba(h, w, CV_8UC4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, geom.data);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RGBA_INTEGER, GL_INT, ids.data);
  glReadBuffer(GL_COLOR_ATTACHMENT2);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  const GLenum err = glGetError();
  im.release();
  if (err != GL_NO_ERROR) throw std::runtime_error("EglRenderer: OpenGL error " + std::to_string(err));

  out.create(w, h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const cv::Vec4f g = geom.at<cv::Vec4f>(v, u);
      const cv::Vec4i id = ids.at<cv::Vec4i>(v, u);
      const bool hit = id[2] == 1;
      out.depth_m.at<float>(v, u) = hit ? g[3] : 0.0f;
      out.normals_C.at<cv::Vec3f>(v, u) = hit ? cv::Vec3f(g[0], g[1], g[2]) : cv::Vec3f(0, 0, 0);
      out.semantic.at<unsigned char>(v, u) = static_cast<unsigned char>(hit ? id[0] : static_cast<int>(SemanticClass::kSky));
      out.instance.at<int>(v, u) = hit ? id[1] : 0;
      const cv::Vec4b c = rgba.at<cv::Vec4b>(v, u);
      out.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(c[0], c[1], c[2]);
    }
  }
}

}  // namespace autoland::datasets
