#include "compare/compare_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "export/atomic_text_file.hpp"

namespace jam::analysis {

namespace {

namespace fs = std::filesystem;

bool gnuplot_available() {
  return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
}

// A label as one quoted data column (gnuplot reads "…" as one string).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c != '"') {
      out += c;
    }
  }
  return out + "\"";
}

// The ranges of one panel: costs and drawable |error| ± stat error, widened on a log scale.
struct PanelRange {
  double cost_low = std::numeric_limits<double>::infinity(), cost_high = 0.0;
  double error_low = std::numeric_limits<double>::infinity(), error_high = 0.0;
};

bool drawable(const ComparedStore& s, const ComparedAnswer& c) {
  return !s.reference && std::abs(c.error) > 0.0 && std::isfinite(c.error) &&
         s.cost.core_seconds > 0.0;
}

PanelRange panel_range(const Comparison& comparison, std::size_t k) {
  PanelRange r;
  for (const auto& s : comparison.stores) {
    if (s.cost.core_seconds > 0.0) {
      r.cost_low = std::min(r.cost_low, s.cost.core_seconds / 1.5);
      r.cost_high = std::max(r.cost_high, s.cost.core_seconds * 1.5);
    }
    const ComparedAnswer& c = s.answers[k];
    if (drawable(s, c)) {
      const double sigma = std::isfinite(c.error_stat) ? c.error_stat : 0.0;
      r.error_low = std::min(r.error_low, std::abs(c.error) / 10.0);
      r.error_high = std::max(r.error_high, (std::abs(c.error) + sigma) * 3.0);
    }
  }
  if (!(r.cost_high > 0.0)) {
    r.cost_low = 1.0;
    r.cost_high = 10.0;
  }
  if (!(r.error_high > 0.0)) {
    r.error_low = 1e-6;
    r.error_high = 1.0;
  }
  return r;
}

// Three data blocks for panel k: the candidates' points (cost, |error|, bar low, bar high,
// significance 1/0/-1, label), the Pareto front by cost, the reference at the panel's foot. An
// empty block holds one row of missing values ('?'): gnuplot merges the separators around a
// block without rows, which would shift the index of every later block.
void write_panel_data(std::ostream& out, const Comparison& comparison, std::size_t k,
                      const PanelRange& range) {
  const double foot = range.error_low * 1.15;
  std::vector<std::pair<double, double>> front;
  out << "# " << comparison.stores.front().answers[k].answer.name
      << ": cost |error| low high significant label\n";
  bool drawn = false;
  for (const auto& s : comparison.stores) {
    const ComparedAnswer& c = s.answers[k];
    if (drawable(s, c)) {
      drawn = true;
      const double e = std::abs(c.error);
      const double sigma = std::isfinite(c.error_stat) ? c.error_stat : 0.0;
      out << s.cost.core_seconds << ' ' << e << ' ' << std::max(e - sigma, foot) << ' ' << e + sigma
          << ' ' << (c.significant ? (*c.significant ? 1 : 0) : -1) << ' ' << quoted(s.label)
          << '\n';
    }
    if (c.pareto && (s.reference || drawable(s, c))) {
      front.emplace_back(s.cost.core_seconds, s.reference ? foot : std::abs(c.error));
    }
  }
  if (!drawn) {  // a block of one missing row keeps the blocks' index numbers
    out << "? ? ? ? ? ?\n";
  }
  std::sort(front.begin(), front.end());
  out << "\n\n# Pareto front\n";
  for (const auto& [cost, error] : front) {
    out << cost << ' ' << error << '\n';
  }
  if (front.empty()) {
    out << "? ?\n";
  }
  const ComparedStore& reference = comparison.stores.front();
  out << "\n\n# reference\n"
      << reference.cost.core_seconds << ' ' << foot << ' '
      << quoted(reference.label + " (reference)") << "\n\n\n";
}

// The tics of a log axis over [low, high]: gnuplot's powers of ten over two decades or more,
// otherwise five values spaced evenly in log, to two significant digits.
std::string log_tics(const char* axis, double low, double high) {
  std::ostringstream gp;
  if (high / low >= 100.0) {
    gp << "set " << axis << "tics autofreq\nset format " << axis << " '10^{%L}'\n";
    return gp.str();
  }
  gp << "set format " << axis << " '%.2g'\nset " << axis << "tics (";
  for (int k = 0; k < 5; ++k) {
    char value[32];
    std::snprintf(value, sizeof value, "%.2g", low * std::pow(high / low, (k + 0.5) / 5.0));
    gp << (k ? ", " : "") << value;
  }
  gp << ")\n";
  return gp.str();
}

std::string panel_script(const Comparison& comparison, std::size_t k, const PanelRange& range) {
  const ComparedStore& reference = comparison.stores.front();
  std::ostringstream gp;
  gp.precision(10);
  gp << "set title '" << reference.answers[k].answer.name << "' noenhanced\n"
     << "set xrange [" << range.cost_low << ":" << range.cost_high << "]\n"
     << "set yrange [" << range.error_low << ":" << range.error_high << "]\n"
     << log_tics("x", range.cost_low, range.cost_high)
     << log_tics("y", range.error_low, range.error_high);
  if (!std::isfinite(reference.answers[k].answer.value)) {
    gp << "set label 1 'no value in the reference' at graph 0.5, graph 0.5 center\n"
       << "unset arrow 1\nplot 1/0 notitle\nunset label 1\n";
    return gp.str();
  }
  const std::size_t block = 3 * k;
  gp << "set arrow 1 from " << reference.cost.core_seconds << ", graph 0 to "
     << reference.cost.core_seconds << ", graph 1 nohead dt 2 lc rgb 'gray40'\n"
     << "plot 'compare.dat' index " << block + 1 << " u 1:2 w l lw 2 lc rgb '#cc3311' t "
     << "'Pareto front', '' index " << block << " u 1:2:3:4 w yerrorbars pt 7 ps 1.2 "
     << "lc rgb '#0077bb' t '|error| ± stat. error', '' index " << block
     << " u 1:($5 == 1 ? $2 : 1/0) w p pt 6 ps 2.2 lc rgb 'black' t 'significant', '' index "
     << block << " u 1:2:6 w labels left offset 0.7,0.6 noenhanced font ',9' notitle, '' index "
     << block + 2 << " u 1:2 w p pt 9 ps 1.8 lc rgb '#009988' t 'reference (error 0)', '' index "
     << block + 2 << " u 1:2:3 w labels left offset 0.7,0.6 noenhanced font ',9' notitle\n";
  return gp.str();
}

}  // namespace

std::optional<std::string> write_comparison_figure(const Comparison& comparison,
                                                   const fs::path& folder,
                                                   std::vector<std::string>& notes) {
  const fs::path dir = folder / "figures";
  fs::create_directories(dir);
  const std::size_t panels = comparison.stores.front().answers.size(), columns = 3;
  const std::size_t rows = (panels + columns - 1) / columns;
  std::ostringstream data, script;
  data.precision(10);
  script.precision(10);
  script << "set terminal pngcairo size " << 520 * columns << "," << 400 * rows
         << " font 'Sans,10'\nset output 'compare.png'\n"
         << "set datafile missing '?'\nset logscale xy\n"
         << "set grid lc rgb '#dddddd'\nset key top left font ',8'\n"
         << "set xlabel 'core-seconds'\nset ylabel '|candidate − reference|'\n"
         << "set bars small\nset multiplot layout " << rows << "," << columns
         << " title 'accuracy against cost: |error| of each answer against core-seconds, "
         << "reference " << comparison.stores.front().campaign << "' noenhanced\n";
  for (std::size_t k = 0; k < panels; ++k) {
    const PanelRange range = panel_range(comparison, k);
    write_panel_data(data, comparison, k, range);
    script << panel_script(comparison, k, range);
  }
  script << "unset multiplot\n";
  write_text_file_atomically((dir / "compare.dat").string(),
                             [&](std::ostream& out) { out << data.str(); });
  write_text_file_atomically((dir / "compare.gp").string(),
                             [&](std::ostream& out) { out << script.str(); });
  if (!gnuplot_available()) {
    notes.push_back("gnuplot not installed (apt-get install gnuplot-nox): the script is " +
                    (dir / "compare.gp").string() + ", no PNG was made");
    return std::nullopt;
  }
  fs::remove(dir / "compare.png");
  const std::string command = "cd '" + dir.string() + "' && gnuplot compare.gp > compare.log 2>&1";
  if (std::system(command.c_str()) != 0 || !fs::exists(dir / "compare.png")) {
    notes.push_back("gnuplot failed on " + (dir / "compare.gp").string() + " (see compare.log)");
    return std::nullopt;
  }
  return "figures/compare.png";
}

}  // namespace jam::analysis
