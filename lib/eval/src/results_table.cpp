#include "lanegeo/eval/results_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace lanegeo::eval {
namespace {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string cellAte(const MethodSummary* m) { return m ? fixed(m->ate_rmse_m, 3) : "-"; }
std::string cellRpe(const MethodSummary* m) {
  if (!m) return "-";
  return fixed(m->rpe_translation_mean_m, 3) + " / " + fixed(m->rpe_rotation_mean_deg, 3);
}
std::string cellCoverage(const MethodSummary* m) {
  return m ? fixed(100.0 * m->coverage, 1) + " %" : "-";
}
std::string cellTime(const MethodSummary* m) { return m ? fixed(m->run_time_s, 2) : "-"; }
std::string cellLatLon(const MethodSummary* m) {
  return m ? fixed(m->lateral_rmse_m, 3) + " / " + fixed(m->longitudinal_rmse_m, 3) : "-";
}
std::string cellExcursion(const MethodSummary* m) {
  return m ? fixed(m->longest_lateral_excursion_s, 1) : "-";
}
std::string cellConsistency(const MethodSummary* m) {
  if (!m) return "-";
  if (!std::isfinite(m->ellipse95_share)) return "n/a";
  const std::string nees = std::isinf(m->nees_mean) ? "inf" : fixed(m->nees_mean, 2);
  return nees + " / " + fixed(100.0 * m->ellipse95_share, 1) + " %";
}

constexpr const char* kLatLonTitle =
    "Lateral / longitudinal RMSE (m): error across / along the ground-truth heading";
constexpr const char* kExcursionTitle = "Longest stretch with lateral error > 0.5 m (s)";
constexpr const char* kConsistencyTitle =
    "Covariance: mean NEES of the 2-D position (2 if consistent) / frames inside the 95 % ellipse";

using CellFn = std::string (*)(const MethodSummary*);

/// A text grid: first row is the header; cell strings already formatted.
using Grid = std::vector<std::vector<std::string>>;

Grid makeGrid(const ResultsTable& t, CellFn cell) {
  Grid g;
  std::vector<std::string> header{"dataset"};
  header.insert(header.end(), t.columns.begin(), t.columns.end());
  g.push_back(header);
  for (const auto& row : t.rows) {
    std::vector<std::string> line{row.dataset};
    for (const auto& c : t.columns) line.push_back(cell(t.find(row, c)));
    g.push_back(line);
  }
  return g;
}

std::vector<std::size_t> columnWidths(const Grid& g) {
  std::vector<std::size_t> w(g.front().size(), 0);
  for (const auto& line : g)
    for (std::size_t c = 0; c < line.size(); ++c) w[c] = std::max(w[c], line[c].size());
  return w;
}

/// Each grid line padded to fixed widths (first column left-aligned, others right).
std::vector<std::string> padGrid(const Grid& g) {
  const auto w = columnWidths(g);
  std::vector<std::string> out;
  for (const auto& line : g) {
    std::string s;
    for (std::size_t c = 0; c < line.size(); ++c) {
      const std::string pad(w[c] - line[c].size(), ' ');
      s += (c == 0) ? line[c] + pad : "  " + pad + line[c];
    }
    out.push_back(s);
  }
  return out;
}

void appendBlock(std::ostringstream& os, const std::string& title, const Grid& g) {
  os << title << "\n";
  for (const auto& l : padGrid(g)) os << "  " << l << "\n";
}

void appendMarkdown(std::ostringstream& os, const std::string& title, const Grid& g) {
  os << "### " << title << "\n\n";
  for (std::size_t r = 0; r < g.size(); ++r) {
    os << "|";
    for (const auto& cell : g[r]) os << " " << cell << " |";
    os << "\n";
    if (r == 0) {
      os << "|";
      for (std::size_t c = 0; c < g[r].size(); ++c) os << (c == 0 ? " --- |" : " ---: |");
      os << "\n";
    }
  }
  os << "\n";
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

MethodSummary summarize(const std::string& method, const TrajectoryErrors& errors,
                        double run_time_s) {
  MethodSummary m;
  m.method = method;
  m.ate_rmse_m = errors.ate_rmse_m;
  m.rpe_translation_mean_m = errors.rpe_translation_mean_m;
  m.rpe_rotation_mean_deg = errors.rpe_rotation_mean_deg;
  m.lateral_rmse_m = errors.lateral_rmse_m;
  m.longitudinal_rmse_m = errors.longitudinal_rmse_m;
  m.longest_lateral_excursion_s = errors.longest_lateral_excursion_s;
  m.nees_mean = errors.nees_mean;
  m.ellipse95_share = errors.ellipse95_share;
  m.coverage = errors.coverage;
  m.matched_frames = errors.matched_frames;
  m.groundtruth_frames = errors.groundtruth_frames;
  m.run_time_s = run_time_s;
  return m;
}

const MethodSummary* ResultsTable::find(const DatasetRow& row,
                                        const std::string& column) const {
  for (const auto& m : row.methods)
    if (m.method == column) return &m;
  return nullptr;
}

std::string renderConsole(const ResultsTable& t) {
  std::ostringstream os;
  const auto ate = padGrid(makeGrid(t, cellAte));
  const auto rpe = padGrid(makeGrid(t, cellRpe));
  std::string ate_title = "ATE (m, RMSE, no alignment)";
  ate_title.resize(std::max(ate_title.size(), ate.front().size()), ' ');
  os << "  " << ate_title << "   |   RPE (translation m / rotation deg, consecutive frames)\n";
  for (std::size_t r = 0; r < ate.size(); ++r) {
    std::string left = ate[r];
    left.resize(ate_title.size(), ' ');
    os << "  " << left << "   |   " << rpe[r] << "\n";
  }
  os << "\n";
  appendBlock(os, kLatLonTitle, makeGrid(t, cellLatLon));
  os << "\n";
  appendBlock(os, kExcursionTitle, makeGrid(t, cellExcursion));
  os << "\n";
  appendBlock(os, kConsistencyTitle, makeGrid(t, cellConsistency));
  os << "\n";
  appendBlock(os, "Coverage (estimated frames matched / ground-truth frames)",
              makeGrid(t, cellCoverage));
  os << "\n";
  appendBlock(os, "Run time (s)", makeGrid(t, cellTime));
  return os.str();
}

std::string renderMarkdown(const ResultsTable& t) {
  std::ostringstream os;
  appendMarkdown(os, "ATE (m): RMSE of the 2-D position error, no alignment",
                 makeGrid(t, cellAte));
  appendMarkdown(os, "RPE between consecutive frames: translation (m) / rotation (deg)",
                 makeGrid(t, cellRpe));
  appendMarkdown(os, kLatLonTitle, makeGrid(t, cellLatLon));
  appendMarkdown(os, kExcursionTitle, makeGrid(t, cellExcursion));
  appendMarkdown(os, kConsistencyTitle, makeGrid(t, cellConsistency));
  appendMarkdown(os, "Coverage: estimated frames matched / ground-truth frames",
                 makeGrid(t, cellCoverage));
  appendMarkdown(os, "Run time (s)", makeGrid(t, cellTime));
  return os.str();
}

std::string renderJson(const ResultsTable& t) {
  nlohmann::json j;
  j["columns"] = t.columns;
  j["datasets"] = nlohmann::json::array();
  for (const auto& row : t.rows) {
    nlohmann::json r;
    r["name"] = row.dataset;
    r["length_km"] = number(row.length_km);
    r["frames"] = row.frames;
    r["methods"] = nlohmann::json::object();
    for (const auto& m : row.methods) {
      r["methods"][m.method] = {
          {"ate_rmse_m", number(m.ate_rmse_m)},
          {"rpe_translation_mean_m", number(m.rpe_translation_mean_m)},
          {"rpe_rotation_mean_deg", number(m.rpe_rotation_mean_deg)},
          {"lateral_rmse_m", number(m.lateral_rmse_m)},
          {"longitudinal_rmse_m", number(m.longitudinal_rmse_m)},
          {"longest_lateral_excursion_s", number(m.longest_lateral_excursion_s)},
          {"nees_mean", number(m.nees_mean)},
          {"ellipse95_share", number(m.ellipse95_share)},
          {"coverage", number(m.coverage)},
          {"matched_frames", m.matched_frames},
          {"groundtruth_frames", m.groundtruth_frames},
          {"run_time_s", number(m.run_time_s)}};
    }
    j["datasets"].push_back(r);
  }
  return j.dump(2) + "\n";
}

double pathLength(const std::vector<core::StampedPose>& trajectory) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    length_m += std::hypot(trajectory[i].pose.x - trajectory[i - 1].pose.x,
                           trajectory[i].pose.y - trajectory[i - 1].pose.y);
  }
  return length_m;
}

}  // namespace lanegeo::eval
