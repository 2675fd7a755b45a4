// Tables, CSV and JSON of an evaluation (see eval_report.hpp).
#include "app/cli/eval_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/cli/eval_figures.hpp"
#include "core/io/text_file.hpp"

namespace inbetween::cli {

namespace {

std::string fmt(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

using SpaceMethodTable = double[kSpaceCount][kMethodCount];

// The paper's number for method m (Tables 2, 3), "-" for a method the paper does not have.
std::string paper_cell(const PaperRow& paper, Method m, bool tail) {
  switch (m) {
    case Method::kInter: return fmt(tail ? paper.tail_inter : paper.inter);
    case Method::kArtn: return fmt(tail ? paper.tail_artn : paper.artn);
    case Method::kArtnPlus: return fmt(tail ? paper.tail_artn_plus : paper.artn_plus);
    case Method::kHermite:
    case Method::kSlerp:
    case Method::kGroundTruth: break;
  }
  return "-";
}

// One Markdown table (Table 2 or 3) over the three spaces, one column per method (kMethods).
void table(std::ostringstream& o, const char* title, const SpaceMethodTable& v, const Evaluation& ev,
           const PaperRow* paper, bool tail) {
  o << "\n" << title << "\n\n| space |";
  for (Method m : kMethods) o << " " << method_name(m) << " |";
  o << " index |\n|---|";
  for (int k = 0; k < kMethodCount; ++k) o << "---:|";
  o << "---:|\n";
  for (int s = 0; s < kSpaceCount; ++s) {
    o << "| " << space_name(kSpaces[s]) << " |";
    for (int k = 0; k < kMethodCount; ++k) o << " " << fmt(v[s][k]) << " |";
    o << " " << ev.index << " |\n";
  }
  if (paper) {
    o << "| paper (" << paper->style << ", f = " << paper->frames << ") |";
    for (Method m : kMethods) o << " " << paper_cell(*paper, m, tail) << " |";
    o << " " << paper->index << " |\n";
  }
}

Status write_text(const std::filesystem::path& p, const std::string& text) { return write_text_file_atomic(p, text); }

// Header "space,inter,hermite,artn,artnplus" (kMethods order), one row per space.
std::string csv_table(const SpaceMethodTable& v) {
  std::string s = "space";
  for (Method m : kMethods) (s += ',') += method_key(m);
  s += '\n';
  for (int sp = 0; sp < kSpaceCount; ++sp) {
    s += space_key(kSpaces[sp]);
    for (int k = 0; k < kMethodCount; ++k) (s += ',') += fmt(v[sp][k], 6);
    s += '\n';
  }
  return s;
}

}  // namespace

std::string eval_markdown(const Model& m, const Evaluation& ev, const std::string& split, const PaperRow* paper) {
  std::ostringstream o;
  o << "model " << m.info.style << ", f = " << ev.frames << ", ARTN+ index " << ev.index << ", " << ev.animations.size()
    << " test animations (" << split << " split), epochs " << m.info.epochs << " (best " << m.info.best_epoch << ")\n";
  if (ev.feet_cleaned)
    o << "feet: every method's motion foot-cleaned before every measure (--feet " << (ev.feet_by_method ? "default" : "clean")
      << "; docs/metrics.md \"Foot clean-up\")\n";
  table(o, "Table 2: average Eq. 1 error over whole transitions", ev.whole, ev, paper, false);
  table(o, "Table 3: average Eq. 1 error from frame index to f (divided by f, as Eq. 1)", ev.tail, ev, paper, true);
  o << "\nmean per-joint position error (global positions, cm):";
  for (int k = 0; k < kMethodCount; ++k) o << (k ? ", " : " ") << method_name(kMethods[k]) << " " << fmt(ev.mpjpe_cm[k]);
  o << "\n";
  // The field's metrics (docs/metrics.md), frames 2 … f − 1.
  o << "\n| metric (frames 2 … f − 1) |";
  for (Method mm : kMethods) o << " " << method_name(mm) << " |";
  o << "\n|---|";
  for (int k = 0; k < kMethodCount; ++k) o << "---:|";
  o << "\n";
  for (auto [name, v] : {std::pair{"L2P (z-scored global positions)", ev.l2p}, {"L2Q (global quaternions)", ev.l2q},
                         {"NPSS (global quaternions)", ev.npss}}) {
    o << "| " << name << " |";
    for (int k = 0; k < kMethodCount; ++k) o << " " << fmt(v[k], 4) << " |";
    o << "\n";
  }
  // Motion quality (docs/metrics.md "Motion quality"): what an animator sees, ground truth last.
  o << "\n| motion quality | ";
  for (Method mm : kMethods) o << method_name(mm) << " | ";
  o << "ground truth |\n|---|";
  for (int k = 0; k <= kMethodCount; ++k) o << "---:|";
  o << "\n";
  using Field = double MotionQuality::*;
  const std::pair<const char*, Field> rows[] = {
      {"velocity change at x_1 (cm/frame)", &MotionQuality::start_dv},
      {"velocity change at x_f (cm/frame)", &MotionQuality::end_dv},
      {"velocity change at the ARTN+ index (cm/frame)", &MotionQuality::switch_dv},
      {"foot skate (cm per planted frame)", &MotionQuality::skate_cm},
      {"bone-length deviation (cm)", &MotionQuality::bone_cm},
      {"jerk (cm/frame³)", &MotionQuality::jerk}};
  for (auto [name, field] : rows) {
    o << "| " << name << " |";
    for (int k = 0; k < kMethodCount; ++k) o << " " << fmt(ev.quality[k].*field, 3) << " |";
    o << " " << fmt(ev.truth_quality.*field, 3) << " |\n";
  }
  for (auto [name, v] : {std::pair{"x_1 jump / the clip's p95 velocity change", ev.start_dv_ratio},
                         {"x_f jump / the clip's p95 velocity change", ev.end_dv_ratio},
                         {"switch / the clip's p95 velocity change", ev.switch_dv_ratio}}) {
    o << "| " << name << " |";
    for (int k = 0; k < kMethodCount; ++k) o << " " << fmt(v[k], 3) << " |";
    o << " " << (v == ev.switch_dv_ratio ? fmt(ev.truth_switch_dv_ratio, 3) : std::string("–")) << " |\n";
  }
  o << "(key velocities over the " << ev.quality_neighbours << " animations with a clip frame before x_1 and after x_f)\n";
  if (paper) o << "paper numbers: Tables 2 and 3 of Rocha, Freire, Delgado (unnormalized feature space)\n";
  return o.str();
}

Json eval_json(const std::string& model_path, const Model& m, const Evaluation& ev, const std::string& split,
               const PaperRow* paper) {
  auto spaces = [](const SpaceMethodTable& v) {
    Json j = Json::object();
    for (int s = 0; s < kSpaceCount; ++s) {
      Json row = Json::object();
      for (int k = 0; k < kMethodCount; ++k) row.set(method_key(kMethods[k]), v[s][k]);
      j.set(space_key(kSpaces[s]), row);
    }
    return j;
  };
  Json j = Json::object();
  j.set("command", "eval");
  j.set("model", model_path);
  j.set("style", m.info.style);
  j.set("frames", ev.frames);
  j.set("index", ev.index);
  j.set("split", split);
  j.set("key_velocity", ev.key_velocity ? "clip" : "none");
  j.set("feet", !ev.feet_cleaned ? "none" : ev.feet_by_method ? "default" : "clean");
  j.set("animations", static_cast<double>(ev.animations.size()));
  j.set("table2", spaces(ev.whole));
  j.set("table3", spaces(ev.tail));
  Json mp = Json::object();
  for (int k = 0; k < kMethodCount; ++k) mp.set(method_key(kMethods[k]), ev.mpjpe_cm[k]);
  j.set("mpjpe_cm", mp);
  for (auto [key, v] : {std::pair{"l2p", ev.l2p}, {"l2q", ev.l2q}, {"npss", ev.npss}}) {
    Json row = Json::object();
    for (int k = 0; k < kMethodCount; ++k) row.set(method_key(kMethods[k]), v[k]);
    j.set(key, row);
  }
  {
    auto quality = [](const MotionQuality& q) {
      Json r = Json::object();
      r.set("start_dv", q.start_dv);
      r.set("end_dv", q.end_dv);
      r.set("switch_dv", q.switch_dv);
      r.set("skate_cm", q.skate_cm);
      r.set("bone_cm", q.bone_cm);
      r.set("jerk", q.jerk);
      return r;
    };
    Json mq = Json::object();
    for (int k = 0; k < kMethodCount; ++k) {
      Json r = quality(ev.quality[k]);
      r.set("start_dv_ratio", ev.start_dv_ratio[k]);
      r.set("end_dv_ratio", ev.end_dv_ratio[k]);
      r.set("switch_dv_ratio", ev.switch_dv_ratio[k]);
      mq.set(method_key(kMethods[k]), r);
    }
    Json truth = quality(ev.truth_quality);
    truth.set("switch_dv_ratio", ev.truth_switch_dv_ratio);
    mq.set("gt", truth);
    mq.set("animations_with_neighbours", static_cast<double>(ev.quality_neighbours));
    j.set("motion_quality", mq);
  }
  j.set("min_frames", shortest_frames(m.info));
  j.set("fps", m.info.fps);
  if (paper) {
    Json p = Json::object();
    // The paper has no HERMITE: null keeps every method key present.
    p.set("table2", Json(Json::Object{{method_key(Method::kInter), paper->inter}, {method_key(Method::kHermite), nullptr},
                                      {method_key(Method::kArtn), paper->artn}, {method_key(Method::kArtnPlus), paper->artn_plus}}));
    p.set("table3", Json(Json::Object{{method_key(Method::kInter), paper->tail_inter}, {method_key(Method::kHermite), nullptr},
                                      {method_key(Method::kArtn), paper->tail_artn},
                                      {method_key(Method::kArtnPlus), paper->tail_artn_plus}}));
    p.set("index", paper->index);
    j.set("paper", p);
  } else {
    j.set("paper", nullptr);
  }
  return j;
}

Status write_eval_report(const std::filesystem::path& dir, const Model& m, const Evaluation& ev,
                         const std::string& split, const PaperRow* paper) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create the report folder: " + ec.message()};
  if (auto s = write_text(dir / "tables.md", eval_markdown(m, ev, split, paper)); !s) return s;
  if (auto s = write_text(dir / "table2.csv", csv_table(ev.whole)); !s) return s;
  if (auto s = write_text(dir / "table3.csv", csv_table(ev.tail)); !s) return s;
  // clip,start, then <space>_<method> (whole), tail_features_<method>, mpjpe_<method>, kMethods order.
  std::string rows = "clip,start";
  for (int s = 0; s < kSpaceCount; ++s)
    for (Method m : kMethods) ((rows += ',') += space_key(kSpaces[s])) += std::string("_") + method_key(m);
  for (Method m : kMethods) (rows += ",tail_features_") += method_key(m);
  for (Method m : kMethods) (rows += ",mpjpe_") += method_key(m);
  rows += "\n";
  for (const auto& a : ev.animations) {
    ((rows += std::filesystem::path(a.source).filename().string()) += ',') += std::to_string(a.window.start);
    for (int s = 0; s < kSpaceCount; ++s)
      for (int k = 0; k < kMethodCount; ++k) (rows += ',') += fmt(a.whole[s][k], 6);
    for (int k = 0; k < kMethodCount; ++k) (rows += ',') += fmt(a.tail[0][k], 6);
    for (int k = 0; k < kMethodCount; ++k) (rows += ',') += fmt(a.mpjpe_cm[k], 6);
    rows += "\n";
  }
  if (auto s = write_text(dir / "animations.csv", rows); !s) return s;
  return write_eval_figures(dir, m, ev);
}

}  // namespace inbetween::cli
