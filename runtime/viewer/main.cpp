// vmsim-viewer: a live 3D view and plots of a running vmsim simulation, over DDS (docs/viewer.md).
#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>
#include <stb_image_write.h>
#include <CLI/CLI.hpp>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/viewer/config.h"
#include "runtime/viewer/feed.h"
#include "runtime/viewer/frame.h"
#include "runtime/viewer/plots.h"
#include "runtime/viewer/scene.h"
#include "runtime/viewer/stats.h"
#include "runtime/viewer/viewer_model.h"

namespace {

using namespace vmsim::viewer;

constexpr int kExitNoData = 3;

struct Options {
  vmsim::dds::DomainOptions dds;
  std::string config;
  std::string screenshot;
  long frames = -1;
  double after_s = -1.0;
  unsigned after_restarts = 0;
  double fail_if_no_data_s = -1.0;
  int width = 1280, height = 800;
  double fps = 60.0;
  bool stats = false;
};

double wall_now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool write_screenshot(const std::string& path, int w, int h) {
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  // GL's rows start at the bottom; PNG's at the top.
  const size_t row = static_cast<size_t>(w) * 3;
  std::vector<unsigned char> flipped(rgb.size());
  for (int y = 0; y < h; ++y)
    std::copy_n(&rgb[static_cast<size_t>(h - 1 - y) * row], row, &flipped[static_cast<size_t>(y) * row]);
  return stbi_write_png(path.c_str(), w, h, 3, flipped.data(), static_cast<int>(row)) != 0;
}

/// Mouse on the 3D view: left drag turns, right or middle drag pans, wheel zooms.
void handle_camera_input(Camera& cam) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!ImGui::IsItemHovered()) return;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
    cam.orbit(static_cast<double>(io.MouseDelta.x), static_cast<double>(io.MouseDelta.y));
  if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || ImGui::IsMouseDown(ImGuiMouseButton_Middle))
    cam.pan(static_cast<double>(io.MouseDelta.x), static_cast<double>(io.MouseDelta.y));
  if (io.MouseWheel != 0.0f) cam.zoom(static_cast<double>(io.MouseWheel));
}

void draw_status(const ViewerModel& m, const ViewerConfig& cfg, const Options& o, double wall_s,
                 double frame_ms, std::uint64_t rejected) {
  const RunStatus& s = m.status();
  const bool live = m.receiving(wall_s);
  if (live)
    ImGui::TextColored(ImVec4(0.4f, 1.0f, 0.4f, 1.0f), "RECEIVING on DDS domain %u", o.dds.domain_id);
  else if (m.samples() == 0)
    ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.3f, 1.0f), "NO DATA: nothing received on DDS domain %u yet",
                       o.dds.domain_id);
  else
    ImGui::TextColored(ImVec4(1.0f, 0.3f, 0.3f, 1.0f),
                       "NO DATA for %.1f s on DDS domain %u (simulator stopped?)", m.silence_s(wall_s),
                       o.dds.domain_id);
  ImGui::SameLine(420.0f);
  ImGui::Text("scenario: %s", s.scenario.empty() ? "-" : s.scenario.c_str());
  ImGui::Separator();
  ImGui::Text("simulation time  %10.2f s", s.received ? s.sim_time_s : m.time_s());
  ImGui::SameLine(260.0f);
  ImGui::Text("real-time factor  %6.3f", s.real_time_factor);
  ImGui::SameLine(480.0f);
  ImGui::Text("overruns  %llu", static_cast<unsigned long long>(s.overruns));
  const std::string mode =
      automation_mode_text(cfg.scene, m.has(cfg.scene.automation_mode), m.get(cfg.scene.automation_mode));
  ImGui::Text("automation  %s", mode.empty() ? "- (no signal)" : mode.c_str());
  ImGui::SameLine(260.0f);
  ImGui::Text("dropped samples   %llu", static_cast<unsigned long long>(s.samples_dropped));
  ImGui::SameLine(480.0f);
  ImGui::Text("restarts seen  %llu", static_cast<unsigned long long>(m.restarts()));
  if (s.faults > 0)
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.2f, 1.0f), "device faults  %u: %s", s.faults,
                       s.last_fault.c_str());
  else
    ImGui::Text("device faults  none");
  ImGui::SameLine(480.0f);
  ImGui::Text("frame %.1f ms, rejected %llu", frame_ms, static_cast<unsigned long long>(rejected));
}

int run(const Options& o) {
  ViewerConfig cfg = o.config.empty() ? default_config() : load_config(o.config);
  ViewerModel model(cfg.history_s, 100.0);
  Geometry geometry = Geometry::plant_defaults();
  DdsFeed feed(o.dds);

  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::fprintf(stderr, "vmsim-viewer: SDL_Init: %s (is DISPLAY set? tests run under xvfb-run)\n",
                 SDL_GetError());
    return 1;
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_Window* window =
      SDL_CreateWindow("vmsim viewer", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height,
                       SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  SDL_GLContext gl = window ? SDL_GL_CreateContext(window) : nullptr;
  if (!gl) {
    std::fprintf(stderr, "vmsim-viewer: no OpenGL 3.3 window: %s\n", SDL_GetError());
    if (window) SDL_DestroyWindow(window);
    SDL_Quit();
    return 1;
  }
  SDL_GL_MakeCurrent(window, gl);
  int depth_bits = 0;
  if (SDL_GL_GetAttribute(SDL_GL_DEPTH_SIZE, &depth_bits) != 0 || depth_bits < 16) {
    std::fprintf(stderr, "vmsim-viewer: the OpenGL window has no depth buffer (%d bits)\n", depth_bits);
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return 1;
  }
  SDL_GL_SetSwapInterval(1);  // vsync where there is a display; the loop also paces itself

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed: no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(window, gl);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int rc = 0;
  {
    SceneRenderer scene;
    Camera camera;
    Trail tip_trail, ref_trail, tool_ref_trail;
    std::uint64_t restarts_seen = 0;
    const double start_wall = wall_now_s();
    double first_sample_t = std::numeric_limits<double>::quiet_NaN();
    double frame_ms = 0.0;
    FramePacer pacer(o.fps, start_wall);
    std::vector<FillRect> fills;
    FrameStats stats;
    bool quit = false;
    for (long frame = 0; !quit; ++frame) {
      SDL_Event ev;
      while (SDL_PollEvent(&ev)) {
        ImGui_ImplSDL2_ProcessEvent(&ev);
        if (ev.type == SDL_QUIT) quit = true;
        if (ev.type == SDL_KEYDOWN && !ImGui::GetIO().WantCaptureKeyboard) {
          if (ev.key.keysym.sym == SDLK_ESCAPE || ev.key.keysym.sym == SDLK_q) quit = true;
          if (ev.key.keysym.sym == SDLK_f) camera.follow = !camera.follow;
          if (ev.key.keysym.sym == SDLK_r) camera = Camera{};
        }
      }
      const double wall = wall_now_s();
      const double t_frame0 = wall;
      feed.poll(model, geometry, wall);
      stats.samples(model.samples(), model.stream_samples(DdsFeed::kOdometryStream), wall);
      if (model.restarts() != restarts_seen) {
        restarts_seen = model.restarts();
        std::printf("vmsim-viewer: simulator restart seen (%llu so far)\n",
                    static_cast<unsigned long long>(restarts_seen));
        std::fflush(stdout);
        tip_trail.clear();
        ref_trail.clear();
        tool_ref_trail.clear();
        first_sample_t = std::numeric_limits<double>::quiet_NaN();
      }
      if (model.samples() > 0 && std::isnan(first_sample_t)) {
        first_sample_t = model.time_s();
        std::printf("vmsim-viewer: receiving, first sample at simulation time %.3f s\n", first_sample_t);
        std::fflush(stdout);
      }
      const bool live = model.receiving(wall);
      const SceneInput input =
          make_scene(model, geometry, cfg.scene, tip_trail, ref_trail, tool_ref_trail, !live);

      int w = 0, h = 0;
      SDL_GL_GetDrawableSize(window, &w, &h);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplSDL2_NewFrame();
      ImGui::NewFrame();
      const ImVec2 size = ImGui::GetIO().DisplaySize;
      const float left_w = std::floor(size.x * 0.58f), status_h = 118.0f;
      // No window backgrounds: the windows tile the screen, so the clear below paints their
      // colour once, instead of a blended textured quad over every pixel (llvmpipe: ~10 ms).
      constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                          ImGuiWindowFlags_NoBackground;

      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(left_w, size.y - status_h));
      ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
      ImGui::Begin("3D view (drag: turn, right drag: pan, wheel: zoom, F: follow, R: reset)", nullptr,
                   kFixed | ImGuiWindowFlags_NoScrollbar);
      const ImVec2 avail = ImGui::GetContentRegionAvail();
      const float fb_scale = size.x > 0 ? static_cast<float>(w) / size.x : 1.0f;
      const ImVec2 img_pos = ImGui::GetCursorScreenPos();
      // The scene is drawn into this rectangle of the framebuffer before the UI (below); the
      // item here is for the mouse.
      ImGui::Dummy(avail);
      const int view_x = static_cast<int>(img_pos.x * fb_scale),
                view_w = static_cast<int>(avail.x * fb_scale);
      const int view_h = static_cast<int>(avail.y * fb_scale);
      const int view_y = h - static_cast<int>((img_pos.y + avail.y) * fb_scale);  // GL: from the bottom
      handle_camera_input(camera);
      if (!live) {
        const char* msg =
            model.samples() == 0 ? "NO DATA - waiting for the simulator" : "NO DATA - simulator silent";
        ImDrawList* dl = ImGui::GetWindowDrawList();
        ImGui::SetWindowFontScale(2.0f);
        const ImVec2 ts = ImGui::CalcTextSize(msg);
        const ImVec2 p(img_pos.x + (avail.x - ts.x) / 2, img_pos.y + 20);
        dl->AddRectFilled(ImVec2(p.x - 12, p.y - 6), ImVec2(p.x + ts.x + 12, p.y + ts.y + 6),
                          IM_COL32(120, 0, 0, 220));
        dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), p, IM_COL32(255, 255, 255, 255), msg);
        ImGui::SetWindowFontScale(1.0f);
      }
      ImGui::End();
      ImGui::PopStyleVar();

      ImGui::SetNextWindowPos(ImVec2(0, size.y - status_h));
      ImGui::SetNextWindowSize(ImVec2(left_w, status_h));
      ImGui::Begin("Status", nullptr, kFixed);
      draw_status(model, cfg, o, wall, frame_ms, feed.rejected());
      ImGui::End();

      ImGui::SetNextWindowPos(ImVec2(left_w, 0));
      ImGui::SetNextWindowSize(ImVec2(size.x - left_w, size.y));
      ImGui::Begin("Plots", nullptr, kFixed | ImGuiWindowFlags_NoScrollbar);
      const float plot_w = ImGui::GetContentRegionAvail().x;
      const float n = static_cast<float>(std::max<size_t>(cfg.plots.size(), 1));
      const float plot_h = (ImGui::GetContentRegionAvail().y - (n - 1) * ImGui::GetStyle().ItemSpacing.y) / n;
      fills.clear();
      for (const PlotSpec& p : cfg.plots) draw_plot(p, model, cfg.window_s, plot_w, plot_h, fills);
      ImGui::End();

      ImGui::Render();
      glViewport(0, 0, w, h);
      const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
      glClearColor(bg.x * bg.w, bg.y * bg.w, bg.z * bg.w, 1.0f);  // as blended over black
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      scene.render(input, camera, view_x, view_y, view_w, view_h);
      glEnable(GL_SCISSOR_TEST);
      for (const FillRect& f : fills) {
        const auto fx0 = static_cast<int>(f.x0 * fb_scale), fx1 = static_cast<int>(f.x1 * fb_scale);
        const auto fy1 = static_cast<int>(f.y1 * fb_scale), fy0 = static_cast<int>(f.y0 * fb_scale);
        glScissor(fx0, h - fy1, fx1 - fx0, fy1 - fy0);
        glClearColor(f.r, f.g, f.b, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
      }
      glDisable(GL_SCISSOR_TEST);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

      // Screenshot: after N frames, or once S seconds of simulation time have been received.
      const bool by_frames = o.frames >= 0 && frame + 1 >= o.frames;
      const bool by_time = o.after_s >= 0 && !std::isnan(first_sample_t) &&
                           model.restarts() >= o.after_restarts &&
                           model.time_s() - first_sample_t >= o.after_s;
      const double silent_s = model.samples() == 0 ? wall - start_wall : model.silence_s(wall);
      const bool no_data = o.fail_if_no_data_s >= 0 && silent_s > o.fail_if_no_data_s;
      if (!o.screenshot.empty() && (by_frames || by_time || no_data)) {
        if (!write_screenshot(o.screenshot, w, h)) {
          std::fprintf(stderr, "vmsim-viewer: cannot write %s\n", o.screenshot.c_str());
          rc = 1;
        } else {
          std::printf(
              "vmsim-viewer: wrote %s (%dx%d) at frame %ld, simulation time %.2f s, %llu samples, "
              "%llu restarts\n",
              o.screenshot.c_str(), w, h, frame + 1, model.time_s(),
              static_cast<unsigned long long>(model.samples()),
              static_cast<unsigned long long>(model.restarts()));
        }
        quit = true;
      } else if (by_frames || by_time) {
        quit = true;
      }
      if (no_data) {
        std::fprintf(stderr, "vmsim-viewer: nothing received on DDS domain %u for %.1f s\n", o.dds.domain_id,
                     o.fail_if_no_data_s);
        rc = kExitNoData;
        quit = true;
      }
      SDL_GL_SwapWindow(window);
      const double now = wall_now_s();
      frame_ms = 1000.0 * (now - t_frame0);
      stats.frame(t_frame0, now);
      // Pace to the frame rate (vsync may be absent, e.g. under Xvfb).
      const double sleep = pacer.sleep_s(now);
      if (sleep > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(sleep));
    }
    if (o.stats) {
      std::printf("vmsim-viewer --stats (%dx%d, --fps %g):\n%s", o.width, o.height, o.fps,
                  stats.report().c_str());
    } else {
      std::printf("vmsim-viewer: %llu frames, %.1f frames/s; work per frame p50 %.1f ms, max %.1f ms\n",
                  static_cast<unsigned long long>(stats.frames()), stats.fps(), stats.work_ms().p50,
                  stats.work_ms().max);
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  SDL_GL_DeleteContext(gl);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vmsim-viewer: live 3D view, plots and status of a running vmsim simulation over DDS "
      "(docs/viewer.md). Mouse on the 3D view: drag turns, right drag pans, wheel zooms; "
      "keys F (follow the machine), R (reset the camera), Q / Esc (quit)."};
  Options o;
  auto* domain = app.add_option("--domain", o.dds.domain_id,
                                "DDS domain of the simulator (default: ROS_DOMAIN_ID, else 0)");
  app.add_flag("--loopback", o.dds.loopback, "DDS on 127.0.0.1 only (simulator on this machine, tests)");
  app.add_option("--interface", o.dds.interfaces, "network interface(s) for DDS, by name or address");
  app.add_option("--dds-config", o.dds.config_file, "Cyclone DDS XML configuration file");
  app.add_option("--config", o.config, "viewer config (YAML: plots, scene signal names; docs/viewer.md)")
      ->check(CLI::ExistingFile);
  app.add_option("--screenshot", o.screenshot,
                 "write the window to this PNG and exit (with --frames or --after)");
  app.add_option("--frames", o.frames, "stop after this many frames")->check(CLI::NonNegativeNumber);
  app.add_option("--after", o.after_s, "stop once this much simulation time [s] has been received")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--after-restarts", o.after_restarts,
                 "with --after: count only after this many simulator restarts were seen");
  app.add_option("--headless-fail-if-no-data", o.fail_if_no_data_s,
                 "exit with code 3 when nothing arrived within this many wall seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--width", o.width, "window width [px]")->check(CLI::Range(320, 8192));
  app.add_option("--height", o.height, "window height [px]")->check(CLI::Range(240, 8192));
  app.add_flag("--stats", o.stats,
               "at the end, print frame interval and work per frame (p50, p95, max), frames/s and the rate "
               "of samples received");
  app.add_option("--fps", o.fps, "frame rate [1/s]")->check(CLI::Range(1.0, 240.0))->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; a bad command line: 2, as vmsim
  }
  try {
    if (domain->count() == 0) o.dds.domain_id = vmsim::dds::default_domain_id();
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim-viewer: %s\n", e.what());
    return 1;
  }
}
