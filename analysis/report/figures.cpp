#include "report/figures.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

#include "envelope/failure_criteria.hpp"
#include "envelope/octahedral_plane.hpp"

namespace jam::analysis {

namespace {

namespace fs = std::filesystem;

const char* preamble =
    "set key top left box opaque\n"
    "set grid lc rgb '#dddddd'\n";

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

// The formats every figure is drawn in; the script's variable `format` chooses one (png when
// unset), so that `gnuplot -e "format='svg'" NAME.gp` redraws a figure.
const char* const formats[] = {"png", "pdf", "svg"};

// The lines that choose the terminal of figure name, width × height pixels (PDF: at 100 per
// inch), and its output file NAME.FORMAT.
std::string terminal(const std::string& name, int width, int height) {
  char text[512];
  std::snprintf(text, sizeof text,
                "if (!exists('format')) format = 'png'\n"
                "if (format eq 'png') { set terminal pngcairo size %d,%d font 'Sans,12' }\n"
                "if (format eq 'pdf') { set terminal pdfcairo size %g,%g font 'Sans,12' }\n"
                "if (format eq 'svg') { set terminal svg size %d,%d font 'Sans,12' }\n"
                "set output '%s.'.format\n",
                width, height, width / 100.0, height / 100.0, width, height, name.c_str());
  return text;
}

bool gnuplot_available() {
  return std::system("command -v gnuplot > /dev/null 2>&1") == 0;
}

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
  if (!fit.converged) {
    return "no Eq. 4 fit";
  }
  char text[64];
  std::snprintf(text, sizeof text, "Eq. 4 fit, {/Symbol f}_j = %.4f", fit.law.phi_j);
  return text;
}

}  // namespace

std::vector<std::string> write_figures(const CampaignAnalysis& a, const fs::path& folder,
                                       std::vector<std::string>& notes) {
  const fs::path dir = folder / "figures";
  fs::create_directories(dir / "data");
  std::vector<std::pair<std::string, std::string>> scripts;  // name, script text
  const auto add = [&](const std::string& name, const std::string& body) {
    scripts.emplace_back(name, terminal(name, 900, 650) + preamble + body);
  };

  // Fig. 1: two compressions (φ_0 nearest the paper's 0.5233 and 0.5762) with their fits.
  if (!a.compressions.empty()) {
    const CompressionTest* t1 = reference_test(a, 0.5233);
    const CompressionTest* t2 = reference_test(a, 0.5762);
    write_compression(*t1, dir / "data" / "fig1_a.dat");
    write_compression(*t2, dir / "data" / "fig1_b.dat");
    char body[4096];
    std::snprintf(
        body, sizeof body,
        "set multiplot layout 1,2\n"
        "set xlabel 'solid fraction {/Symbol f}'\nset ylabel \"p' = p/E\"\n"
        "set logscale y\nset format y '10^{%%L}'\nset yrange [1e-7:0.05]\n"
        "set title \"p'–{/Symbol f} and Eq. 4 fits (C = Z^4); dashed: the paper's "
        "{/Symbol f}_j = 0.5779, 0.5924\"\n"
        "set arrow 1 from 0.5779, graph 0 to 0.5779, graph 1 nohead dt 2 lc rgb 'gray40'\n"
        "set arrow 2 from 0.5924, graph 0 to 0.5924, graph 1 nohead dt 2 lc rgb 'gray40'\n"
        "plot 'data/fig1_a.dat' u 1:2 w p pt 7 ps 0.4 t '{/Symbol f}_0 = %.4f', "
        "'' u 1:5 w l lw 2 t '%s', "
        "'data/fig1_b.dat' u 1:2 w p pt 5 ps 0.4 t '{/Symbol f}_0 = %.4f', "
        "'' u 1:5 w l lw 2 t '%s'\n"
        "unset logscale y\nset format y '%%g'\nset yrange [*:*]\nset ylabel 'Z^4'\n"
        "set title 'coordination without rattlers'\n"
        "plot 'data/fig1_a.dat' u 1:4 w p pt 7 ps 0.4 t '{/Symbol f}_0 = %.4f', "
        "'data/fig1_b.dat' u 1:4 w p pt 5 ps 0.4 t '{/Symbol f}_0 = %.4f'\n"
        "unset multiplot\n",
        t1->phi_0, fit_title(t1->fit_z4).c_str(), t2->phi_0, fit_title(t2->fit_z4).c_str(),
        t1->phi_0, t2->phi_0);
    scripts.emplace_back("fig1", terminal("fig1", 1400, 600) + preamble + body);

    // Fig. 2a: φ_j against φ_0.
    auto out = data_file(dir / "data" / "fig2a.dat");
    out << "# phi_0 phi_j_z4 error phi_j_z phi_j_threshold\n";
    for (const auto& t : a.compressions) {
      out << t.phi_0 << ' ' << t.fit_z4.law.phi_j << ' ' << t.fit_z4.standard_error.phi_j << ' '
          << t.fit_z.law.phi_j << ' ' << (t.phi_j_threshold ? *t.phi_j_threshold : NAN) << '\n';
    }
    char body2[1024];
    std::snprintf(body2, sizeof body2,
                  "set xlabel 'initial solid fraction {/Symbol f}_0'\n"
                  "set ylabel 'jamming density {/Symbol f}_j'\n"
                  "set title 'jamming density against insertion density'\n"
                  "plot 'data/fig2a.dat' u 1:2:3 w yerrorbars pt 7 t 'Eq. 4, C = Z^4', "
                  "'' u 1:4 w p pt 6 t 'Eq. 4, C = Z', '' u 1:5 w p pt 2 t \"first p' > 1e-5\", "
                  "0.575 w l dt 2 lc rgb 'gray' t 'paper {/Symbol f}_{jm}', "
                  "%s '-' w p pt 9 ps 2 lc rgb 'red' t 'paper reference'\n"
                  "0.5233 0.5779\n0.5762 0.5924\ne\n",
                  std::isfinite(a.phi_jm.phi_jm)
                      ? (std::to_string(a.phi_jm.phi_jm) +
                         " w l lw 2 lc rgb 'black' t 'this campaign {/Symbol f}_{jm}', ")
                            .c_str()
                      : "");
    add("fig2a", body2);
  } else {
    notes.push_back("figures 1, 2a: no compression test in the store");
  }

  // The loosest and densest jammed lines, drawn in Fig. 2b, 4 and 6.
  std::string lines;
  if (a.loosest && a.densest) {
    write_compression(a.compressions[*a.loosest], dir / "data" / "loosest.dat");
    write_compression(a.compressions[*a.densest], dir / "data" / "densest.dat");
    char text[512];
    std::snprintf(text, sizeof text,
                  "'data/loosest.dat' u 1:2 w l lw 2 lc rgb 'blue' t 'loosest jammed "
                  "({/Symbol f}_j = %.4f)', 'data/densest.dat' u 1:2 w l lw 2 lc rgb 'red' t "
                  "'densest jammed ({/Symbol f}_j = %.4f)'",
                  a.compressions[*a.loosest].fit_z4.law.phi_j,
                  a.compressions[*a.densest].fit_z4.law.phi_j);
    lines = text;
  }
  const std::string pressure_axes =
      "set xlabel 'solid fraction {/Symbol f}'\nset ylabel \"p' = p/E\"\n"
      "set logscale y\nset format y '10^{%L}'\nset yrange [1e-6:1]\n"
      "set key top left font ',10'\n";

  // Fig. 2b and 4: specimens between the lines.
  {
    auto dense = data_file(dir / "data" / "specimens.dat");
    dense << "# phi p set\n";
    for (const auto& s : a.specimens) {
      dense << s.phi << ' ' << std::max(s.pressure, 1e-9) << ' ' << s.label.set << '\n';
    }
  }
  if (!a.specimens.empty()) {
    add("fig2b", pressure_axes + "set title 'saved specimens between the jammed lines'\nplot " +
                     (lines.empty() ? "" : lines + ", ") +
                     "'data/specimens.dat' u 1:2 w p pt 7 ps 0.8 t 'specimens'\n");
    add("fig4", pressure_axes + "set title 'all specimens'\nplot " +
                    (lines.empty() ? "" : lines + ", ") +
                    "'data/specimens.dat' u 1:(strstrt(strcol(3),'loose') > 0 ? $2 : 1/0) w p "
                    "pt 7 ps 0.8 t 'specimens of loose sets', '' u 1:(strstrt(strcol(3),'loose') "
                    "> 0 ? 1/0 : $2) w p pt 5 ps 0.8 t 'other specimens'\n");
  } else {
    notes.push_back("figures 2b, 4: no saved specimen in the store");
  }

  // Fig. 3a: p' against μ_0, one series per φ_0l; Fig. 3b: specimens and two unloading curves.
  if (!a.friction.empty()) {
    std::map<double, std::vector<const FrictionPoint*>> by_phi;
    for (const auto& f : a.friction) {
      by_phi[f.phi_0l].push_back(&f);
    }
    std::string plot = "plot ";
    int block = 0;
    auto out = data_file(dir / "data" / "fig3a.dat");
    for (const auto& [phi, points] : by_phi) {
      out << "# phi_0l = " << phi << "\n";
      for (const auto* f : points) {
        out << f->mu_0 << ' ' << std::max(f->pressure, 1e-9) << '\n';
      }
      out << "\n\n";
      plot += std::string(block ? ", " : "") + "'data/fig3a.dat' index " + std::to_string(block) +
              " u 1:2 w lp pt 7 t '{/Symbol f}_{0l} = " + std::to_string(phi).substr(0, 4) + "'";
      ++block;
    }
    add("fig3a",
        "set xlabel 'friction during preparation {/Symbol m}_0'\nset ylabel \"p' = p/E\"\n"
        "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
        "set title \"pressure after the {/Symbol m} = 0.5 relaxation (paper: zero below a "
        "critical {/Symbol m}_0, peak at 0.5)\"\nset arrow from 0.5, graph 0 to 0.5, graph 1 "
        "nohead dt 2\n" +
            plot + "\n");
  } else {
    notes.push_back("figure 3a: no varying-friction job in the store");
  }
  if (!a.unloading.empty()) {
    auto out = data_file(dir / "data" / "fig3b.dat");
    for (std::size_t k = 0; k < std::min<std::size_t>(2, a.unloading.size()); ++k) {
      for (std::size_t i = 0; i < a.unloading[k].phi.size(); ++i) {
        out << a.unloading[k].phi[i] << ' ' << std::max(a.unloading[k].pressure[i], 1e-9) << '\n';
      }
      out << "\n\n";
    }
    add("fig3b", pressure_axes +
                     "set title 'varying-friction specimens and two unloading curves'\nplot " +
                     (lines.empty() ? "" : lines + ", ") +
                     "'data/fig3b.dat' index 0 w l lw 2 t 'unloading 1', '' index 1 w l lw 2 t "
                     "'unloading 2', 'data/specimens.dat' u 1:2 w p pt 7 ps 0.8 t 'specimens'\n");
  } else {
    notes.push_back("figure 3b: no expansion (unloading) in the store");
  }

  // Fig. 5: stress components of one isochoric test (steady, b nearest 0.5) against ε_1.
  const CriticalState* example = nullptr;
  for (const auto& s : a.critical_states) {
    const bool better = !example || (s.steady.status == SteadyStateStatus::steady &&
                                     (example->steady.status != SteadyStateStatus::steady ||
                                      std::abs(s.b - 0.5) < std::abs(example->b - 0.5)));
    if (better) {
      example = &s;
    }
  }
  if (example) {
    auto out = data_file(dir / "data" / "fig5.dat");
    out << "# eps1 sxx syy szz p q\n";
    for (std::size_t k = 0; k < example->axial_strain.size(); ++k) {
      const auto& s = example->stress[k];
      out << example->axial_strain[k] << ' ' << s[0] << ' ' << s[1] << ' ' << s[2] << ' '
          << example->pressure_series[k] << ' ' << example->deviatoric_series[k] << '\n';
    }
    char title[256];
    std::snprintf(
        title, sizeof title, "set title 'isochoric shear, b = %.2f, {/Symbol f} = %.4f (%s %zu)'\n",
        example->b, example->phi, plain_text(example->label.set).c_str(), example->label.set_index);
    add("fig5", std::string(title) +
                    "set xlabel 'axial strain {/Symbol e}_1'\nset ylabel 'stress / E'\n"
                    "plot 'data/fig5.dat' u 1:2 w l lw 2 t '{/Symbol s}_{11}', '' u 1:3 w l lw 2 "
                    "t '{/Symbol s}_{22}', '' u 1:4 w l lw 2 t '{/Symbol s}_{33}', '' u 1:5 w l "
                    "lw 2 dt 2 t \"p'\", '' u 1:6 w l lw 2 dt 3 t 'q'\n");
  } else {
    notes.push_back("figure 5: no shear test in the store");
  }

  // Fig. 6: critical states and liquefied ends against the loosest jammed line.
  if (!a.critical_states.empty()) {
    std::string continued;
    if (a.loosest_line.first.size() >= 2) {
      auto line = data_file(dir / "data" / "loosest_line.dat");
      for (std::size_t k = 0; k < a.loosest_line.first.size(); ++k) {
        if (a.loosest_line.second[k] >= a.loosest_line_measured_to) {
          line << a.loosest_line.first[k] << ' ' << a.loosest_line.second[k] << '\n';
        }
      }
      continued =
          ", 'data/loosest_line.dat' w l lw 2 dt 2 lc rgb 'blue' t 'loosest jammed, "
          "continued by its Eq. 4 fit'";
    }
    auto out = data_file(dir / "data" / "fig6.dat");
    out << "# phi p kind(0 steady, 1 liquefied, 2 other)\n";
    for (const auto& s : a.critical_states) {
      const int kind = s.steady.status == SteadyStateStatus::steady ? 0 : s.liquefied ? 1 : 2;
      out << s.phi << ' ' << std::max(s.pressure, 1e-9) << ' ' << kind << '\n';
    }
    std::string csl;
    if (a.critical_state_line.converged) {
      // Drawn over the pressures of the states it was fitted to: extrapolated, φ_c + λ p'^ξ
      // says nothing (its φ_c is the least constrained of the three).
      double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
      for (const auto& s : a.critical_states) {
        if (s.steady.status == SteadyStateStatus::steady) {
          lowest = std::min(lowest, s.pressure);
          highest = std::max(highest, s.pressure);
        }
      }
      const auto& law = a.critical_state_line.law;
      csl = ", [x=" + exact(lowest) + ":" + exact(highest) + "] '+' u (" + exact(law.phi_c) +
            " + " + exact(law.lambda) + " * $1**" + exact(law.xi) +
            "):1 w l lw 2 dt 2 lc rgb 'black' t 'critical state line (fit, over its points)'";
    }
    add("fig6", pressure_axes +
                    "set title 'critical states against the loosest jammed line'\n"
                    "set label 1 'liquefied ends drawn at 1e-6' at graph 0.02, graph 0.04\n"
                    "plot " +
                    (lines.empty() ? "" : lines + ", ") +
                    "'data/fig6.dat' u 1:($3 == 0 ? $2 : 1/0) w p pt 7 ps 1.2 t 'critical "
                    "states', '' u 1:($3 == 1 ? 1e-6 : 1/0) w p pt 6 ps 1.2 t 'liquefied', '' u "
                    "1:($3 == 2 ? $2 : 1/0) w p pt 3 t 'not steady'" +
                    continued + csl + "\n");
  } else {
    notes.push_back("figure 6: no shear test in the store");
  }

  // Fig. 7: the octahedral plane with the fitted envelopes.
  std::size_t steady = 0;
  {
    auto out = data_file(dir / "data" / "fig7_points.dat");
    for (const auto& s : a.critical_states) {
      if (s.steady.status == SteadyStateStatus::steady && s.pressure > 0.0) {
        const OctahedralPoint pt = octahedral_point(s.principal);
        out << pt.x << ' ' << pt.y << '\n';
        ++steady;
      }
    }
  }
  if (steady > 0) {
    auto out = data_file(dir / "data" / "fig7_envelopes.dat");
    // The paper's envelope: Mohr–Coulomb with sin φ = 0.358 (about 21°).
    EnvelopeFit paper;
    paper.constant = 0.358;
    paper.converged = true;
    const std::pair<FailureCriterion, const EnvelopeFit*> fits[4] = {
        {FailureCriterion::mohr_coulomb, &a.mohr_coulomb},
        {FailureCriterion::lade_duncan, &a.lade_duncan},
        {FailureCriterion::matsuoka_nakai, &a.matsuoka_nakai},
        {FailureCriterion::mohr_coulomb, &paper}};
    for (const auto& [criterion, fit] : fits) {
      for (int k = 0; k <= 360 && fit->converged; ++k) {
        const double angle = 2.0 * std::numbers::pi * k / 360.0;
        // The envelopes have the six-fold symmetry of the principal stresses: fold into
        // [0, π/3] for the radius.
        double folded = std::fmod(angle, 2.0 * std::numbers::pi / 3.0);
        if (folded > std::numbers::pi / 3.0) {
          folded = 2.0 * std::numbers::pi / 3.0 - folded;
        }
        const double r = envelope_radius(criterion, fit->constant, folded);
        out << r * std::sin(angle) << ' ' << r * std::cos(angle) << '\n';
      }
      out << "\n\n";
    }
    char title[256];
    std::snprintf(title, sizeof title,
                  "set title 'critical states in the octahedral plane (MC: %.1f°; paper about "
                  "21°)'\n",
                  a.friction_angle.degrees);
    add("fig7", std::string(title) +
                    "set size square\nset key outside right top\n"
                    "set xlabel '(σ_2 − σ_3)/(√2 p)'\n"
                    "set ylabel '(2σ_1 − σ_2 − σ_3)/(√6 p)'\nset xrange [-0.8:0.8]\n"
                    "set yrange [-0.8:0.8]\n"
                    "plot 'data/fig7_envelopes.dat' index 0 w l lw 2 t 'Mohr–Coulomb', '' "
                    "index 1 w l lw 2 t 'Lade–Duncan', '' index 2 w l lw 2 t 'Matsuoka–Nakai', "
                    "'' index 3 w l lw 1 dt 2 lc rgb 'gray40' t 'paper: Mohr–Coulomb, 21°', "
                    "'data/fig7_points.dat' w p pt 7 ps 1.2 lc rgb 'black' t 'critical states'\n");
  } else {
    notes.push_back("figure 7: no steady critical state in the store");
  }

  for (const auto& [name, text] : scripts) {
    std::ofstream(dir / (name + ".gp")) << text;
  }
  std::vector<std::string> produced;
  if (!gnuplot_available()) {
    notes.push_back("gnuplot not installed (apt-get install gnuplot-nox): the scripts are in " +
                    dir.string() + ", no PNG was made");
    return produced;
  }
  for (const auto& [name, text] : scripts) {
    bool drawn = true;
    fs::remove(dir / (name + ".log"));
    for (const char* format : formats) {
      const std::string command = "cd '" + dir.string() + "' && gnuplot -e \"format='" + format +
                                  "'\" '" + name + ".gp' >> '" + name + ".log' 2>&1";
      drawn = drawn && std::system(command.c_str()) == 0 && fs::exists(dir / (name + "." + format));
    }
    if (drawn) {
      produced.push_back("figures/" + name + ".png");
    } else {
      notes.push_back("gnuplot failed on " + name + ".gp (see figures/" + name + ".log)");
    }
  }
  return produced;
}

}  // namespace jam::analysis
