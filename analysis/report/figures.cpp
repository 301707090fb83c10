#include "report/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

#include "envelope/failure_criteria.hpp"
#include "envelope/octahedral_plane.hpp"
#include "report/paper_values.hpp"

namespace jam::analysis {

namespace {

namespace fs = std::filesystem;

const char* preamble =
    "set key top left box opaque\n"
    "set grid lc rgb '#dddddd'\n";

const char* pressure_axes =
    "set xlabel 'solid fraction {/Symbol f}'\nset ylabel \"p' = p/E\"\n"
    "set logscale y\nset format y '10^{%L}'\nset yrange [1e-6:1]\n"
    "set key top left font ',10'\n";

std::ofstream data_file(const fs::path& path) {
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(path.string() + ": cannot write");
  }
  out.precision(10);
  return out;
}

// x as gnuplot reads it back, to the last bit.
std::string exact(double x) {
  std::ostringstream text;
  text << std::setprecision(17) << x;
  return text.str();
}

// x as written by hand (six significant digits at most): the paper's values.
std::string written(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

// x with digits decimals.
std::string fixed(double x, int digits) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << x;
  return text.str();
}

// The formats every figure is drawn in; the script's variable `format` chooses one (png when
// unset), so that `gnuplot -e "format='svg'" NAME.gp` redraws a figure.
const char* const formats[] = {"png", "pdf", "svg"};

// The lines that choose the terminal of figure name, width × height pixels (PDF: at 100 per
// inch), and its output file NAME.FORMAT.
std::string terminal(const std::string& name, int width, int height) {
  const std::string pixels = std::to_string(width) + "," + std::to_string(height);
  const std::string inches = written(width / 100.0) + "," + written(height / 100.0);
  return "if (!exists('format')) format = 'png'\n"
         "if (format eq 'png') { set terminal pngcairo size " +
         pixels +
         " font 'Sans,12' }\n"
         "if (format eq 'pdf') { set terminal pdfcairo size " +
         inches +
         " font 'Sans,12' }\n"
         "if (format eq 'svg') { set terminal svg size " +
         pixels +
         " font 'Sans,12' }\n"
         "set output '" +
         name + ".'.format\n";
}

bool gnuplot_available() {
  return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
}

// A name as literal text in a single-quoted gnuplot string (enhanced mode reads '_' as a
// subscript).
std::string plain_text(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string fit_title(const JammingFit& fit) {
  return fit.converged ? "Eq. 4 fit, {/Symbol f}_j = " + fixed(fit.law.phi_j, 4) : "no Eq. 4 fit";
}

// The scripts of the figures being made, under dir, and what could not be drawn.
struct Figures {
  fs::path dir;
  std::vector<std::string>& notes;
  std::vector<std::pair<std::string, std::string>> scripts;  // name, script text

  // A figure of the default size.
  void add(const std::string& name, const std::string& body) {
    scripts.emplace_back(name, terminal(name, 900, 650) + preamble + body);
  }
  fs::path data(const std::string& file) const { return dir / "data" / file; }
};

// Writes a compression test's rows and its Eq. 4 fit (evaluated at the measured φ and Z⁴).
void write_compression(const CompressionTest& t, const fs::path& path) {
  auto out = data_file(path);
  out << "# phi p z z4 p_fit_z4\n";
  for (std::size_t k = 0; k < t.phi.size(); ++k) {
    const double fit = t.fit_z4.converged && t.phi[k] > t.fit_z4.law.phi_j
                           ? jamming_pressure(t.fit_z4.law, t.phi[k], t.z4[k])
                           : NAN;
    out << t.phi[k] << ' ' << t.pressure[k] << ' ' << t.z[k] << ' ' << t.z4[k] << ' ' << fit
        << '\n';
  }
}

// Fig. 1: two compressions (φ_0 nearest the paper's two) with their fits.
void figure_1(const CampaignAnalysis& a, Figures& f) {
  const auto& [first, second] = paper::reference_compressions;
  const CompressionTest* t1 = reference_test(a, first.phi_0);
  const CompressionTest* t2 = reference_test(a, second.phi_0);
  write_compression(*t1, f.data("fig1_a.dat"));
  write_compression(*t2, f.data("fig1_b.dat"));
  const std::string phi_j1 = written(first.phi_j), phi_j2 = written(second.phi_j);
  const std::string body =
      "set multiplot layout 1,2\n"
      "set xlabel 'solid fraction {/Symbol f}'\nset ylabel \"p' = p/E\"\n"
      "set logscale y\nset format y '10^{%L}'\nset yrange [1e-7:0.05]\n"
      "set title \"p'–{/Symbol f} and Eq. 4 fits (C = Z^4); dashed: the paper's "
      "{/Symbol f}_j = " +
      phi_j1 + ", " + phi_j2 + "\"\nset arrow 1 from " + phi_j1 + ", graph 0 to " + phi_j1 +
      ", graph 1 nohead dt 2 lc rgb 'gray40'\nset arrow 2 from " + phi_j2 + ", graph 0 to " +
      phi_j2 +
      ", graph 1 nohead dt 2 lc rgb 'gray40'\n"
      "set key bottom right\n"
      "plot 'data/fig1_a.dat' u 1:2 w p pt 7 ps 0.4 lc rgb 'dark-violet' t '{/Symbol f}_0 = " +
      fixed(t1->phi_0, 4) + "', '' u 1:5 w l lw 2 lc rgb 'black' t '" + fit_title(t1->fit_z4) +
      "', 'data/fig1_b.dat' u 1:2 w p pt 5 ps 0.4 lc rgb 'dark-orange' t '{/Symbol f}_0 = " +
      fixed(t2->phi_0, 4) + "', '' u 1:5 w l lw 2 dt 2 lc rgb 'black' t '" + fit_title(t2->fit_z4) +
      "'\nunset logscale y\nset format y '%g'\nset yrange [*:*]\nset ylabel 'Z^4'\n"
      "set title 'coordination without rattlers'\n"
      "plot 'data/fig1_a.dat' u 1:4 w p pt 7 ps 0.4 lc rgb 'dark-violet' t '{/Symbol f}_0 = " +
      fixed(t1->phi_0, 4) +
      "', 'data/fig1_b.dat' u 1:4 w p pt 5 ps 0.4 lc rgb 'dark-orange' t '{/Symbol f}_0 = " +
      fixed(t2->phi_0, 4) + "'\nunset multiplot\n";
  f.scripts.emplace_back("fig1", terminal("fig1", 1400, 600) + preamble + body);
}

// Fig. 2a: φ_j against φ_0.
void figure_2a(const CampaignAnalysis& a, Figures& f) {
  auto out = data_file(f.data("fig2a.dat"));
  out << "# phi_0 phi_j_z4 error phi_j_z phi_j_threshold\n";
  for (const auto& t : a.compressions) {
    out << t.phi_0 << ' ' << t.fit_z4.law.phi_j << ' ' << t.fit_z4.standard_error.phi_j << ' '
        << t.fit_z.law.phi_j << ' ' << (t.phi_j_threshold ? *t.phi_j_threshold : NAN) << '\n';
  }
  std::string this_campaign;
  if (std::isfinite(a.phi_jm.phi_jm)) {
    this_campaign = exact(a.phi_jm.phi_jm) +
                    " w l lw 2 lc rgb 'black' t 'this campaign {/Symbol f}_{jm}, plateau mean (" +
                    fixed(a.phi_jm.phi_jm, 4) + ")', ";
  }
  if (std::isfinite(a.phi_jm.phi_jm_minimal)) {
    this_campaign += exact(a.phi_jm.phi_jm_minimal) +
                     " w l lw 2 dt 3 lc rgb 'black' t 'this campaign {/Symbol f}_{jm}, minimal "
                     "(10 % quantile, " +
                     fixed(a.phi_jm.phi_jm_minimal, 4) + ")', ";
  }
  std::string reference_points;
  for (const auto& r : paper::reference_compressions) {
    reference_points += written(r.phi_0) + " " + written(r.phi_j) + "\n";
  }
  f.add("fig2a",
        "set xlabel 'initial solid fraction {/Symbol f}_0'\n"
        "set ylabel 'jamming density {/Symbol f}_j'\n"
        "set title 'jamming density against insertion density'\n"
        "plot 'data/fig2a.dat' u 1:2:3 w yerrorbars pt 7 t 'Eq. 4, C = Z^4', "
        "'' u 1:4 w p pt 6 t 'Eq. 4, C = Z', '' u 1:5 w p pt 2 t \"first p' > 1e-5\", " +
            written(paper::minimal_jamming_density) +
            " w l dt 2 lc rgb 'gray' t 'paper {/Symbol f}_{jm}', " + this_campaign +
            "'-' w p pt 9 ps 2 lc rgb 'red' t 'paper reference'\n" + reference_points + "e\n");
}

// The loosest and densest jammed lines as plot items (drawn in Fig. 2b, 3b, 4 and 6), followed
// by ", "; empty without them.
std::string jammed_lines(const CampaignAnalysis& a, const Figures& f) {
  if (!a.loosest || !a.densest) {
    return "";
  }
  write_compression(a.compressions[*a.loosest], f.data("loosest.dat"));
  write_compression(a.compressions[*a.densest], f.data("densest.dat"));
  return "'data/loosest.dat' u 1:2 w l lw 2 lc rgb 'blue' t 'loosest jammed ({/Symbol f}_j = " +
         fixed(a.compressions[*a.loosest].fit_z4.law.phi_j, 4) +
         ")', 'data/densest.dat' u 1:2 w l lw 2 lc rgb 'red' t 'densest jammed ({/Symbol f}_j = " +
         fixed(a.compressions[*a.densest].fit_z4.law.phi_j, 4) + ")', ";
}

// The saved specimens with their roles (Fig. 2b, 3b and 4 draw them).
void write_specimens(const CampaignAnalysis& a, const Figures& f) {
  auto out = data_file(f.data("specimens.dat"));
  out << "# phi p role\n";
  for (const auto& s : a.specimens) {
    out << s.phi << ' ' << std::max(s.pressure, 1e-9) << ' ' << campaign::role_name(s.role) << '\n';
  }
}

// Fig. 2b: the specimens of isotropic compression between the jammed lines; Fig. 4: the loose
// (varying-friction) specimens among them. A specimen below p' = 1e-6 (unjammed) is drawn on the
// axis as an open triangle, and counted in its key.
void figures_2b_and_4(const CampaignAnalysis& a, const std::string& lines, Figures& f) {
  std::size_t dense_below = 0, loose_below = 0;
  for (const auto& s : a.specimens) {
    const bool below = !(s.pressure >= 1e-6);
    dense_below += below && s.role == campaign::JobRole::dense_specimen ? 1 : 0;
    loose_below += below && s.role == campaign::JobRole::loose_specimen ? 1 : 0;
  }
  const auto below_item = [](const char* role, std::size_t count, const char* colour) {
    return count == 0
               ? std::string()
               : ", '' u 1:(strcol(3) eq '" + std::string(role) +
                     "' && $2 < 1e-6 ? 1.3e-6 : 1/0) w p pt 10 ps 1.2 lc rgb '" + colour + "' t '" +
                     std::to_string(count) + " below 10^{-6} (unjammed), on the axis'";
  };
  f.add("fig2b", std::string(pressure_axes) +
                     "set title 'specimens prepared by isotropic compression, between the "
                     "jammed lines'\nplot " +
                     lines +
                     "'data/specimens.dat' u 1:(strcol(3) eq 'dense_specimen' && $2 >= 1e-6 ? "
                     "$2 : 1/0) w p pt 7 ps 0.8 lc rgb 'black' t 'isotropic compression'" +
                     below_item("dense_specimen", dense_below, "black") + "\n");
  f.add("fig4", std::string(pressure_axes) +
                    "set title 'specimens in this study: loose (varying friction) among the "
                    "jammed'\nplot " +
                    lines +
                    "'data/specimens.dat' u 1:(strcol(3) eq 'dense_specimen' && $2 >= 1e-6 ? $2 "
                    ": 1/0) w p pt 7 ps 0.6 lc rgb 'gray50' t 'isotropic compression', '' u "
                    "1:(strcol(3) eq 'loose_specimen' && $2 >= 1e-6 ? $2 : 1/0) w p pt 5 ps 0.9 "
                    "lc rgb 'dark-green' t 'varying friction (loose)'" +
                    below_item("loose_specimen", loose_below, "dark-green") + "\n");
}

// Fig. 3a: p' against μ_0, one series per φ_0l.
void figure_3a(const CampaignAnalysis& a, Figures& f) {
  std::map<double, std::vector<const FrictionPoint*>> by_phi;
  for (const auto& point : a.friction) {
    by_phi[point.phi_0l].push_back(&point);
  }
  std::string plot = "plot ";
  int block = 0;
  auto out = data_file(f.data("fig3a.dat"));
  for (const auto& [phi, points] : by_phi) {
    out << "# phi_0l = " << phi << "\n";
    for (const auto* point : points) {
      out << point->mu_0 << ' ' << std::max(point->pressure, 1e-9) << '\n';
    }
    out << "\n\n";
    plot += std::string(block ? ", " : "") + "'data/fig3a.dat' index " + std::to_string(block) +
            " u 1:2 w lp pt 7 t '{/Symbol f}_{0l} = " + std::to_string(phi).substr(0, 4) + "'";
    ++block;
  }
  f.add("fig3a",
        "set xlabel 'friction during preparation {/Symbol m}_0'\nset ylabel \"p' = p/E\"\n"
        "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
        "set title \"pressure after the {/Symbol m} = 0.5 relaxation (paper: zero below a "
        "critical {/Symbol m}_0, peak at 0.5)\"\nset arrow from 0.5, graph 0 to 0.5, graph 1 "
        "nohead dt 2\n" +
            plot + "\n");
}

// Fig. 3b: the specimens and two unloading curves.
void figure_3b(const CampaignAnalysis& a, const std::string& lines, Figures& f) {
  auto out = data_file(f.data("fig3b.dat"));
  for (std::size_t k = 0; k < std::min<std::size_t>(2, a.unloading.size()); ++k) {
    for (std::size_t i = 0; i < a.unloading[k].phi.size(); ++i) {
      out << a.unloading[k].phi[i] << ' ' << std::max(a.unloading[k].pressure[i], 1e-9) << '\n';
    }
    out << "\n\n";
  }
  f.add("fig3b", std::string(pressure_axes) +
                     "set title 'varying-friction specimens and two unloading curves'\nplot " +
                     lines +
                     "'data/fig3b.dat' index 0 w l lw 2 t 'unloading 1', '' index 1 w l lw 2 t "
                     "'unloading 2', 'data/specimens.dat' u 1:2 w p pt 7 ps 0.8 t 'specimens'\n");
}

// Fig. 5: the stress components, p' and q of every isochoric test against ε_1, a panel each (at
// most kFigure5Panels, spread evenly over the tests when there are more; the fabric figure has
// every test's q/p').
constexpr std::size_t kFigure5Panels = 12;

void figure_5(const CampaignAnalysis& a, Figures& f) {
  const std::size_t n = a.critical_states.size();
  const std::size_t panels = std::min(n, kFigure5Panels);
  const std::size_t columns = std::min<std::size_t>(panels, 3);
  const std::size_t rows = (panels + columns - 1) / columns;
  auto out = data_file(f.data("fig5.dat"));
  out << "# one block per shear test drawn (gnuplot index): eps1 sxx syy szz p q\n";
  std::string body = "set multiplot layout " + std::to_string(rows) + "," +
                     std::to_string(columns) + " title 'isochoric shear" +
                     (panels < n ? " (" + std::to_string(panels) + " of " + std::to_string(n) +
                                       " tests; fabric.png shows every q/p\\')"
                                 : std::string(", every test")) +
                     "'\nset xlabel '{/Symbol e}_1'\nset ylabel 'stress / E'\n"
                     "set key top left font ',8' samplen 2\n";
  for (std::size_t k = 0; k < panels; ++k) {
    const CriticalState& s = a.critical_states[panels == n ? k : k * (n - 1) / (panels - 1)];
    for (std::size_t r = 0; r < s.axial_strain.size(); ++r) {
      const auto& stress = s.stress[r];
      out << s.axial_strain[r] << ' ' << stress[0] << ' ' << stress[1] << ' ' << stress[2] << ' '
          << s.pressure_series[r] << ' ' << s.deviatoric_series[r] << '\n';
    }
    out << "\n\n";
    const std::string block = "'data/fig5.dat' index " + std::to_string(k);
    body += "set title '" + plain_text(s.label.set) + " " + std::to_string(s.label.set_index) +
            ": b = " + fixed(s.b, 2) + ", {/Symbol f} = " + fixed(s.phi, 4) + "' font ',10'\n" +
            (k == 1 ? "unset key\n" : "") + "plot " + block +
            " u 1:2 w l lw 2 lc rgb 'dark-violet' t '{/Symbol s}_{11}', " + block +
            " u 1:3 w l lw 2 lc rgb 'dark-green' t '{/Symbol s}_{22}', " + block +
            " u 1:4 w l lw 2 lc rgb 'dark-orange' t '{/Symbol s}_{33}', " + block +
            " u 1:5 w l lw 2 dt 2 lc rgb 'black' t \"p'\", " + block +
            " u 1:6 w l lw 2 lc rgb 'black' t 'q'\n";
  }
  body += "unset multiplot\n";
  f.scripts.emplace_back(
      "fig5", terminal("fig5", 1200, static_cast<int>(70 + 330 * rows)) + preamble + body);
}

// Whether a shear test's rows hold its fabric (rows of format 1 do not).
bool fabric_recorded(const CriticalState& s) {
  return !s.fabric_series.empty() &&
         std::ranges::all_of(s.fabric_series, [](double x) { return std::isfinite(x); });
}

// The fabric figure: q/p' and the fabric anisotropy F_a of every shear test against ε_1, one
// colour per test in both panels (tests without a recorded fabric are left out).
void figure_fabric(const CampaignAnalysis& a, Figures& f) {
  auto out = data_file(f.data("fabric.dat"));
  out << "# one block per shear test (gnuplot index): eps1 q/p fabric_anisotropy\n";
  std::string ratio_items, fabric_items;
  int block = 0;
  for (const auto& s : a.critical_states) {
    if (!fabric_recorded(s)) {
      continue;
    }
    out << "# " << s.label.set << ' ' << s.label.set_index << " b " << s.b << '\n';
    for (std::size_t k = 0; k < s.axial_strain.size(); ++k) {
      const double ratio =
          s.pressure_series[k] > 0.0 ? s.deviatoric_series[k] / s.pressure_series[k] : NAN;
      out << s.axial_strain[k] << ' ' << ratio << ' ' << s.fabric_series[k] << '\n';
    }
    out << "\n\n";
    const std::string item = "'data/fabric.dat' index " + std::to_string(block) + " u 1:";
    const std::string style = " w l lw 2 lc " + std::to_string(block + 1);
    if (block > 0) {
      ratio_items += ", ";
      fabric_items += ", ";
    }
    ratio_items += item + "2" + style + " notitle";
    fabric_items += item + "($3 > 0 ? $3 : 1/0)" + style + " t '" + plain_text(s.label.set) + " " +
                    std::to_string(s.label.set_index) + ", b = " + fixed(s.b, 2) + "'";
    ++block;
  }
  f.scripts.emplace_back(
      "fabric", terminal("fabric", 900, 900) + preamble +
                    "set multiplot layout 2,1\n"
                    "set xlabel 'axial strain {/Symbol e}_1 of the shear'\n"
                    "set ylabel \"q/p'\"\nset title 'stress ratio and fabric of every shear test'\n"
                    "unset key\nplot " +
                    ratio_items +
                    "\nset title 'fabric anisotropy of the load-bearing contacts (gaps: no "
                    "load-bearing network, Z^4 = 0)'\nset key\n"
                    "set ylabel 'F_a = (3/2 a:a)^{1/2}'\nset key bottom right font ',9'\n"
                    "plot " +
                    fabric_items + "\nunset multiplot\n");
}

// The critical state line as a plot item over the pressures of the states it was fitted to
// (extrapolated, φ_c + λ p'^ξ says nothing: its φ_c is the least constrained of the three).
std::string critical_state_line_item(const CampaignAnalysis& a) {
  if (!a.critical_state_line.converged) {
    return "";
  }
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  for (const auto& s : a.critical_states) {
    if (s.steady.status == SteadyStateStatus::steady) {
      lowest = std::min(lowest, s.pressure);
      highest = std::max(highest, s.pressure);
    }
  }
  const auto& law = a.critical_state_line.law;
  return ", [x=" + exact(lowest) + ":" + exact(highest) + "] '+' u (" + exact(law.phi_c) + " + " +
         exact(law.lambda) + " * $1**" + exact(law.xi) +
         "):1 w l lw 2 dt 2 lc rgb 'black' t 'critical state line (fit, over its points)'";
}

// Fig. 6: the critical states and liquefied ends against the loosest jammed line as measured
// (the plateau tests' mean with its 95 % band) and against Eq. 4 at φ_jm.
void figure_6(const CampaignAnalysis& a, Figures& f) {
  std::string line_items;
  if (a.loosest_jammed_samples.size() >= 2) {
    auto band = data_file(f.data("fig6_band.dat"));
    band << "# phi p': the band phi_LJ -+ 2 standard errors, a closed polygon\n";
    const auto& samples = a.loosest_jammed_samples;
    for (const auto& s : samples) {
      band << s[1] - 2.0 * (std::isfinite(s[2]) ? s[2] : 0.0) << ' ' << s[0] << '\n';
    }
    for (auto s = samples.rbegin(); s != samples.rend(); ++s) {
      band << (*s)[1] + 2.0 * (std::isfinite((*s)[2]) ? (*s)[2] : 0.0) << ' ' << (*s)[0] << '\n';
    }
    auto mean = data_file(f.data("fig6_line.dat"));
    mean << "# phi_LJ p'\n";
    for (const auto& s : samples) {
      mean << s[1] << ' ' << s[0] << '\n';
    }
    line_items =
        "'data/fig6_band.dat' w filledcurves closed fs transparent solid 0.25 noborder "
        "lc rgb 'blue' t 'loosest jammed line, 95 % band', 'data/fig6_line.dat' w l lw 2 "
        "lc rgb 'blue' t 'loosest jammed line: " +
        std::to_string(a.loosest_jammed_line->tests()) + " plateau tests, measured', ";
  }
  if (a.eq4_line_at_phi_jm.first.size() >= 2) {
    auto eq4 = data_file(f.data("fig6_eq4.dat"));
    eq4 << "# phi p': Eq. 4 at phi_jm\n";
    for (std::size_t k = 0; k < a.eq4_line_at_phi_jm.first.size(); ++k) {
      eq4 << a.eq4_line_at_phi_jm.first[k] << ' ' << a.eq4_line_at_phi_jm.second[k] << '\n';
    }
    line_items +=
        "'data/fig6_eq4.dat' w l lw 2 dt 2 lc rgb 'dark-green' t 'Eq. 4 at "
        "{/Symbol f}_{jm} = " +
        fixed(a.phi_jm.phi_jm, 4) + "', ";
  }
  auto out = data_file(f.data("fig6.dat"));
  out << "# phi p kind(0 steady and compared, 1 liquefied, 2 other, 3 steady beyond the line)\n";
  std::vector<bool> beyond(a.critical_states.size(), false);
  for (std::size_t k = 0; k < a.csl_vs_loosest_jammed.states.size(); ++k) {
    beyond[a.steady_states[k]] = !a.csl_vs_loosest_jammed.states[k].compared;
  }
  for (std::size_t k = 0; k < a.critical_states.size(); ++k) {
    const auto& s = a.critical_states[k];
    const int kind = beyond[k]                                      ? 3
                     : s.steady.status == SteadyStateStatus::steady ? 0
                     : s.liquefied                                  ? 1
                                                                    : 2;
    out << s.phi << ' ' << std::max(s.pressure, 1e-9) << ' ' << kind << '\n';
  }
  const std::string verdict =
      a.csl_vs_loosest_jammed.compared > 0
          ? "{/Symbol D}{/Symbol f} = " + fixed(a.csl_vs_loosest_jammed.signed_mean_dphi, 4) +
                " +- " + fixed(a.csl_vs_loosest_jammed.signed_mean_dphi_error, 4)
          : std::string("no state compared");
  f.add("fig6", std::string(pressure_axes) +
                    "set title 'critical states against the loosest jammed line (" + verdict +
                    ")'\n"
                    "set key bottom right\n"
                    "set label 1 'liquefied ends drawn at 1e-6' at graph 0.02, graph 0.04\n"
                    "plot " +
                    line_items +
                    "'data/fig6.dat' u 1:($3 == 0 ? $2 : 1/0) w p pt 7 ps 1.2 lc rgb 'black' "
                    "t 'critical states'" +
                    (a.csl_vs_loosest_jammed.outside_line > 0
                         ? ", '' u 1:($3 == 3 ? $2 : 1/0) w p pt 4 ps 1.4 lc rgb 'red' t "
                           "'critical states beyond the measured line'"
                         : "") +
                    ", '' u 1:($3 == 1 ? 1e-6 : 1/0) w p pt 6 ps 1.2 t 'liquefied', '' u "
                    "1:($3 == 2 ? $2 : 1/0) w p pt 3 t 'not steady'" +
                    critical_state_line_item(a) + "\n");
}

// Writes the steady critical states in the octahedral plane; returns how many.
std::size_t write_octahedral_points(const CampaignAnalysis& a, const Figures& f) {
  auto out = data_file(f.data("fig7_points.dat"));
  std::size_t steady = 0;
  for (const auto& s : a.critical_states) {
    if (s.steady.status == SteadyStateStatus::steady && s.pressure > 0.0) {
      const OctahedralPoint pt = octahedral_point(s.principal);
      out << pt.x << ' ' << pt.y << '\n';
      ++steady;
    }
  }
  return steady;
}

// Fig. 7: the critical states in the octahedral plane with the fitted envelopes and the
// paper's.
void figure_7(const CampaignAnalysis& a, Figures& f) {
  auto out = data_file(f.data("fig7_envelopes.dat"));
  EnvelopeFit paper_envelope;
  paper_envelope.constant = paper::sin_friction_angle;
  paper_envelope.converged = true;
  const std::pair<FailureCriterion, const EnvelopeFit*> fits[4] = {
      {FailureCriterion::mohr_coulomb, &a.mohr_coulomb},
      {FailureCriterion::lade_duncan, &a.lade_duncan},
      {FailureCriterion::matsuoka_nakai, &a.matsuoka_nakai},
      {FailureCriterion::mohr_coulomb, &paper_envelope}};
  for (const auto& [criterion, fit] : fits) {
    for (int k = 0; k <= 360 && fit->converged; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 360.0;
      // The envelopes have the six-fold symmetry of the principal stresses: fold into [0, π/3]
      // for the radius.
      double folded = std::fmod(angle, 2.0 * std::numbers::pi / 3.0);
      if (folded > std::numbers::pi / 3.0) {
        folded = 2.0 * std::numbers::pi / 3.0 - folded;
      }
      const double r = envelope_radius(criterion, fit->constant, folded);
      out << r * std::sin(angle) << ' ' << r * std::cos(angle) << '\n';
    }
    out << "\n\n";
  }
  const std::string paper_angle = fixed(paper::friction_angle_deg, 0) + "°";
  f.scripts.emplace_back("fig7",
                         terminal("fig7", 800, 900) + preamble +
                             "set title 'critical states in the octahedral plane (MC: " +
                             fixed(a.friction_angle.degrees, 1) + "°; paper about " + paper_angle +
                             ")'\n"
                             "set size square\nset key outside below center maxrows 2 font ',10'\n"
                             "set xlabel '(σ_2 − σ_3)/(√2 p)'\n"
                             "set ylabel '(2σ_1 − σ_2 − σ_3)/(√6 p)'\nset xrange [-0.8:0.8]\n"
                             "set yrange [-0.8:0.8]\n"
                             "plot 'data/fig7_envelopes.dat' index 0 w l lw 4 lc rgb '#b0a0e0' t "
                             "'Mohr–Coulomb (fit)', '' index 1 w l lw 2 lc rgb 'dark-green' t "
                             "'Lade–Duncan', '' index 2 w l lw 2 lc rgb 'dark-orange' t "
                             "'Matsuoka–Nakai', '' index 3 w l lw 2 dt 2 lc rgb 'black' t 'paper: "
                             "Mohr–Coulomb, " +
                             paper_angle +
                             "', 'data/fig7_points.dat' w p pt 7 ps 1.2 lc rgb 'red' t 'critical "
                             "states'\n");
}

// Writes the scripts and runs gnuplot on each in every format; returns the PNGs made.
std::vector<std::string> run_gnuplot(const Figures& f) {
  for (const auto& [name, text] : f.scripts) {
    std::ofstream(f.dir / (name + ".gp")) << text;
  }
  std::vector<std::string> produced;
  if (!gnuplot_available()) {
    f.notes.push_back("gnuplot not installed (apt-get install gnuplot-nox): the scripts are in " +
                      f.dir.string() + ", no PNG was made");
    return produced;
  }
  for (const auto& [name, text] : f.scripts) {
    bool drawn = true;
    fs::remove(f.dir / (name + ".log"));
    for (const char* format : formats) {
      const std::string command = "cd '" + f.dir.string() + "' && gnuplot -e \"format='" + format +
                                  "'\" '" + name + ".gp' >> '" + name + ".log' 2>&1";
      drawn =
          drawn && std::system(command.c_str()) == 0 && fs::exists(f.dir / (name + "." + format));
    }
    if (drawn) {
      produced.push_back("figures/" + name + ".png");
    } else {
      f.notes.push_back("gnuplot failed on " + name + ".gp (see figures/" + name + ".log)");
    }
  }
  return produced;
}

}  // namespace

std::vector<std::string> write_figures(const CampaignAnalysis& a, const fs::path& folder,
                                       std::vector<std::string>& notes) {
  Figures f{folder / "figures", notes, {}};
  fs::create_directories(f.dir / "data");
  // Draws a figure when its data are there, else says what is missing.
  const auto draw = [&](bool has_data, const char* missing, const auto& figure) {
    if (has_data) {
      figure();
    } else {
      notes.push_back(missing);
    }
  };
  draw(!a.compressions.empty(), "figures 1, 2a: no compression test in the store", [&] {
    figure_1(a, f);
    figure_2a(a, f);
  });
  const std::string lines = jammed_lines(a, f);
  write_specimens(a, f);
  draw(!a.specimens.empty(), "figures 2b, 4: no saved specimen in the store",
       [&] { figures_2b_and_4(a, lines, f); });
  draw(!a.friction.empty(), "figure 3a: no varying-friction job in the store",
       [&] { figure_3a(a, f); });
  draw(!a.unloading.empty(), "figure 3b: no expansion (unloading) in the store",
       [&] { figure_3b(a, lines, f); });
  draw(!a.critical_states.empty(), "figure 5: no shear test in the store", [&] { figure_5(a, f); });
  draw(!a.critical_states.empty(), "figure 6: no shear test in the store", [&] { figure_6(a, f); });
  draw(std::ranges::any_of(a.critical_states, fabric_recorded),
       a.critical_states.empty()
           ? "fabric figure: no shear test in the store"
           : "fabric figure: no shear test's rows hold the fabric (rows of format 1, recorded "
             "before 2026-12-20)",
       [&] { figure_fabric(a, f); });
  draw(write_octahedral_points(a, f) > 0, "figure 7: no steady critical state in the store",
       [&] { figure_7(a, f); });
  return run_gnuplot(f);
}

}  // namespace jam::analysis
