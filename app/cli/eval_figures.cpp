// The paper's figures for `inbetween eval --report`, drawn offscreen (OSMesa) with render/plot:
// boxplot.png (per-animation Eq. 1 error of INTER, HERMITE, ARTN, ARTN+: Figures 2, 3) and
// curves.png (per-frame error of 4 sampled test animations, ARTN+ index dashed: Figures 5, 6).
#ifdef INBETWEEN_HAVE_RENDER
#include <cstdio>

#include "app/cli/eval_figures.hpp"
#include "core/random.hpp"
#include "render/figures.hpp"
#include "render/methods.hpp"
#include "render/offscreen/osmesa_context.hpp"
#include "render/plot.hpp"

namespace inbetween::cli {

namespace {

glm::vec4 method_colour(int k) { return render::method_colour(kMethods[k]); }

Status draw_png(render::OffscreenContext& ctx, render::Renderer& r, const render::Figure& fig,
                const std::filesystem::path& path) {
  if (auto s = ctx.resize(fig.width, fig.height); !s) return s;
  if (auto s = render::draw_figure(r, fig); !s) return s;
  if (auto s = render::write_png(ctx.read_pixels(), path.string()); !s) return s;
  std::printf("wrote %s\n", path.string().c_str());
  return Status::ok();
}

std::string title_of(const Model& m, const char* what) {
  return std::string(what) + " - " + m.info.style + ", f = " + std::to_string(m.info.frames);
}

}  // namespace

Status write_eval_figures(const std::filesystem::path& dir, const Model& m, const Evaluation& ev) {
  auto ctx = render::OffscreenContext::create(960, 600);
  if (!ctx) return Error{"figures: " + ctx.message()};
  auto renderer = render::Renderer::create();
  if (!renderer) return Error{"figures: " + renderer.message()};

  // Box plots in the headline space (unnormalized features, cm).
  render::Figure box;
  box.width = 720;
  box.height = 540;
  render::BoxPlot bp;
  bp.title = title_of(m, "Eq. 1 error per test animation");
  bp.y_label = "error, unnormalized features (cm)";
  for (int k = 0; k < kMethodCount; ++k) {
    render::BoxGroup g{method_name(kMethods[k]), {}, method_colour(k)};
    for (const auto& a : ev.animations) g.values.push_back(static_cast<float>(a.whole[0][k]));
    bp.groups.push_back(std::move(g));
  }
  render::add_box_plot(bp, {0, 0, static_cast<float>(box.width), static_cast<float>(box.height)}, box.overlay);
  if (auto s = draw_png(*ctx, *renderer, box, dir / "boxplot.png"); !s) return s;

  // Four sampled animations (seeded, so the figure is reproducible), e_t = ||x̂_t − x_t|| in the
  // headline space. (In normalized features the z-scored root velocity dominates e_t.)
  render::Figure curves;
  curves.width = 960;
  curves.height = 640;
  SplitMix64 rng(2024);
  std::vector<size_t> picks;
  for (int n = 0; n < 4 && !ev.animations.empty(); ++n) picks.push_back(rng.below(ev.animations.size()));
  for (size_t p = 0; p < picks.size(); ++p) {
    const AnimationErrors& a = ev.animations[picks[p]];
    render::LinePlot lp;
    lp.title = std::filesystem::path(a.source).filename().string() + " from frame " + std::to_string(a.window.start);
    lp.x_label = "frame";
    lp.y_label = "error, unnormalized features (cm)";
    lp.dashed_x = ev.index;
    for (int k = 0; k < kMethodCount; ++k)
      lp.series.push_back({method_name(kMethods[k]), std::vector<float>(a.curve[0][k].data(), a.curve[0][k].data() + a.curve[0][k].size()),
                           method_colour(k)});
    // ARTN+ equals ARTN up to the index: draw it wide and pale underneath so both stay visible.
    render::Series& artn_plus = lp.series[method_index(Method::kArtnPlus)];
    artn_plus.width_px = 6.0f;
    artn_plus.colour.a = 0.45f;
    artn_plus.underlay = true;
    const float w = curves.width / 2.0f, h = (curves.height - 30) / 2.0f;
    render::add_line_plot(lp, {w * (p % 2), 34 + h * (p / 2), w, h - 4}, curves.overlay);
  }
  curves.overlay.labels.push_back({title_of(m, ("Per-frame error, dashed: ARTN+ index " + std::to_string(ev.index)).c_str()),
                                   {curves.width / 2.0f, 6}, {0.1f, 0.1f, 0.1f, 1}, 2, render::Anchor::kTopCentre});
  return draw_png(*ctx, *renderer, curves, dir / "curves.png");
}

}  // namespace inbetween::cli
#endif
