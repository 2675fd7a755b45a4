// Tables, CSV and JSON of an evaluation (see eval_report.hpp).
#include "app/cli/eval_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/cli/eval_figures.hpp"

namespace inbetween::cli {

namespace {

std::string fmt(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// One Markdown table (Table 2 or 3) over the three spaces.
void table(std::ostringstream& o, const char* title, const double (&v)[3][3], const Evaluation& ev,
           const PaperRow* paper, bool tail) {
  o << "\n" << title << "\n\n| space | INTER | ARTN | ARTN+ | index |\n|---|---:|---:|---:|---:|\n";
  for (int s = 0; s < 3; ++s)
    o << "| " << space_name(kSpaces[s]) << " | " << fmt(v[s][0]) << " | " << fmt(v[s][1]) << " | " << fmt(v[s][2])
      << " | " << ev.index << " |\n";
  if (paper) {
    o << "| paper (" << paper->style << ", f = " << paper->frames << ") | "
      << fmt(tail ? paper->tail_inter : paper->inter) << " | " << fmt(tail ? paper->tail_artn : paper->artn) << " | "
      << fmt(tail ? paper->tail_artn_plus : paper->artn_plus) << " | " << paper->index << " |\n";
  }
}

Status write_text(const std::filesystem::path& p, const std::string& text) {
  const auto tmp = p.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!(f << text) || !f.flush()) return Error{tmp + ": cannot write"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, p, ec);
  if (ec) return Error{p.string() + ": cannot rename into place: " + ec.message()};
  return Status::ok();
}

std::string csv_table(const double (&v)[3][3]) {
  std::string s = "space,inter,artn,artnplus\n";
  for (int sp = 0; sp < 3; ++sp)
    s += std::string(space_key(kSpaces[sp])) + "," + fmt(v[sp][0], 6) + "," + fmt(v[sp][1], 6) + "," + fmt(v[sp][2], 6) + "\n";
  return s;
}

}  // namespace

std::string eval_markdown(const Model& m, const Evaluation& ev, const std::string& split, const PaperRow* paper) {
  std::ostringstream o;
  o << "model " << m.info.style << ", f = " << ev.frames << ", ARTN+ index " << ev.index << ", " << ev.animations.size()
    << " test animations (" << split << " split), epochs " << m.info.epochs << " (best " << m.info.best_epoch << ")\n";
  table(o, "Table 2: average Eq. 1 error over whole transitions", ev.whole, ev, paper, false);
  table(o, "Table 3: average Eq. 1 error from frame index to f (divided by f, as Eq. 1)", ev.tail, ev, paper, true);
  o << "\nmean per-joint position error (global positions, cm): INTER " << fmt(ev.mpjpe_cm[0]) << ", ARTN "
    << fmt(ev.mpjpe_cm[1]) << ", ARTN+ " << fmt(ev.mpjpe_cm[2]) << "\n";
  if (paper) o << "paper numbers: Tables 2 and 3 of Rocha, Freire, Delgado (unnormalized feature space)\n";
  return o.str();
}

Json eval_json(const std::string& model_path, const Model& m, const Evaluation& ev, const std::string& split,
               const PaperRow* paper) {
  auto spaces = [](const double (&v)[3][3]) {
    Json j = Json::object();
    for (int s = 0; s < 3; ++s) {
      Json row = Json::object();
      for (int k = 0; k < 3; ++k) row.set(method_key(kMethods[k]), v[s][k]);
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
  j.set("animations", static_cast<double>(ev.animations.size()));
  j.set("table2", spaces(ev.whole));
  j.set("table3", spaces(ev.tail));
  Json mp = Json::object();
  for (int k = 0; k < 3; ++k) mp.set(method_key(kMethods[k]), ev.mpjpe_cm[k]);
  j.set("mpjpe_cm", mp);
  if (paper) {
    Json p = Json::object();
    p.set("table2", Json(Json::Object{{"inter", paper->inter}, {"artn", paper->artn}, {"artnplus", paper->artn_plus}}));
    p.set("table3", Json(Json::Object{{"inter", paper->tail_inter}, {"artn", paper->tail_artn}, {"artnplus", paper->tail_artn_plus}}));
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
  std::string rows = "clip,start,features_inter,features_artn,features_artnplus,global_inter,global_artn,global_artnplus,"
                     "normalized_inter,normalized_artn,normalized_artnplus,tail_features_inter,tail_features_artn,"
                     "tail_features_artnplus,mpjpe_inter,mpjpe_artn,mpjpe_artnplus\n";
  for (const auto& a : ev.animations) {
    ((rows += std::filesystem::path(a.source).filename().string()) += ',') += std::to_string(a.window.start);
    for (int s = 0; s < 3; ++s)
      for (int k = 0; k < 3; ++k) (rows += ',') += fmt(a.whole[s][k], 6);
    for (int k = 0; k < 3; ++k) (rows += ',') += fmt(a.tail[0][k], 6);
    for (int k = 0; k < 3; ++k) (rows += ',') += fmt(a.mpjpe_cm[k], 6);
    rows += "\n";
  }
  if (auto s = write_text(dir / "animations.csv", rows); !s) return s;
  return write_eval_figures(dir, m, ev);
}

}  // namespace inbetween::cli
