/// @file
/// jamanalyze: a campaign store (finished or not) to the paper's answers: report.json,
/// report.md, CSV tables and the figures as PNG. With --compare, a reference store and candidate
/// stores of the same campaign with one knob changed to the error of each answer against its
/// cost: compare.csv, compare.json, compare.md and figures/compare.png.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "cli/usage.hpp"
#include "compare/compare_figure.hpp"
#include "compare/compare_files.hpp"
#include "compare/store_comparison.hpp"
#include "export/lammps_data.hpp"
#include "export/lammps_dump.hpp"
#include "export/vtu_file.hpp"
#include "report/campaign_analysis.hpp"
#include "report/figures.hpp"
#include "report/output_manifest.hpp"
#include "report/report_files.hpp"
#include "store/h5md_particles.hpp"
#include "version/build_info.hpp"

namespace {

// The saved specimens an --export list names, each read from the store: refused, naming the
// argument, before anything is written.
struct ExportedSpecimen {
  std::string target, stem;
  jam::core::State state;
};

std::vector<ExportedSpecimen> read_exports(const jam::campaign::StoreReader& store,
                                           const std::vector<std::string>& exports) {
  std::vector<ExportedSpecimen> specimens;
  for (const auto& target : exports) {
    const auto first = target.find('/'), second = target.rfind('/');
    const jam::campaign::StoredJob* job = nullptr;
    if (first != std::string::npos && second != first) {
      for (const auto& j : store.jobs()) {
        if (j.set == target.substr(0, first) &&
            std::to_string(j.set_index) == target.substr(first + 1, second - first - 1)) {
          job = &j;
        }
      }
    }
    if (!job) {
      throw std::invalid_argument("--export " + target +
                                  ": expected SET/INDEX/SPECIMEN naming a job of the store");
    }
    const std::string name = target.substr(second + 1);
    specimens.push_back({target, job->set + "." + std::to_string(job->set_index) + "." + name,
                         store.specimen(*job, name)});
  }
  return specimens;
}

// Writes each exported specimen as OUT/specimens/SET.INDEX.SPECIMEN.vtu, .box.vtu,
// .contacts.vtu, .h5md, .dump, .contacts.dump and .data, and OUT/specimens/specimens.pvd
// collecting every .vtu when there are several.
void export_specimens(const std::vector<ExportedSpecimen>& exports, const std::string& out) {
  std::vector<jam::analysis::CollectionEntry> collection;
  for (const auto& [target, stem, state] : exports) {
    const std::filesystem::path base = std::filesystem::path(out) / "specimens" / stem;
    std::filesystem::create_directories(base.parent_path());
    jam::analysis::write_vtu(base.string() + ".vtu", state);
    jam::analysis::write_box_vtu(base.string() + ".box.vtu", state);
    jam::campaign::write_h5md_file(base.string() + ".h5md", state, target);
    jam::analysis::write_lammps_dump(base.string() + ".dump", state);
    jam::analysis::write_lammps_data(base.string() + ".data", state);
    jam::analysis::write_contacts_vtu(base.string() + ".contacts.vtu", state);
    jam::analysis::write_lammps_contacts_dump(base.string() + ".contacts.dump", state);
    collection.push_back({stem + ".vtu", stem});
    collection.push_back({stem + ".box.vtu", stem + " box"});
    collection.push_back({stem + ".contacts.vtu", stem + " contacts"});
    std::cout << "jamanalyze: wrote " << base.string()
              << ".vtu, .box.vtu and .contacts.vtu (ParaView: grains, cell, force chains), .h5md "
                 "(MDAnalysis, h5py), .dump (OVITO, LAMMPS read_dump), .contacts.dump (LAMMPS "
                 "dump local) and .data (LAMMPS read_data)\n";
  }
  if (exports.size() > 1) {
    const auto pvd = std::filesystem::path(out) / "specimens" / "specimens.pvd";
    jam::analysis::write_pvd(pvd.string(), collection);
    std::cout << "jamanalyze: wrote " << pvd.string() << " (every exported specimen at once)\n";
  }
}

// An analysis's writing into --out: what the analysis before it listed, and the time from which
// the files written count as this analysis's.
struct OutputRun {
  std::string out;
  std::vector<jam::analysis::ListedFile> earlier;
  std::filesystem::file_time_type since;
};

// Creates the output folder (or refuses it) and reads what an earlier jamanalyze wrote there;
// nothing is removed yet.
OutputRun start_output(const std::string& out) {
  jam::analysis::prepare_output_folder(out);
  OutputRun run{out, jam::analysis::read_output_manifest(out), {}};
  run.since = jam::analysis::open_output_manifest(out, run.earlier);
  return run;
}

// Once every file is written: removes the earlier analysis's files this one did not write again
// and that are still as written, and lists this analysis's files.
void finish_output(const OutputRun& run) {
  const auto earlier = jam::analysis::earlier_output(run.out, run.earlier);
  const auto removed = jam::analysis::remove_earlier_output(run.out, earlier);
  jam::analysis::write_output_manifest(run.out, run.since);
  if (!removed.empty()) {
    std::cout << "jamanalyze: removed " << removed.size() << " files an earlier analysis wrote in "
              << run.out << " and this one did not (listed in its " << jam::analysis::manifest_name
              << ")\n";
  }
  for (const auto& left : earlier.left) {
    std::cout << "jamanalyze: left " << run.out << "/" << left << "\n";
  }
}

// Writes into --out with write(); when it fails half way (a full disk), nothing earlier is
// removed and the manifest lists both what this analysis wrote and the earlier files it did not
// replace, so that the next analysis still removes them.
template <class Write>
void write_output(const std::string& out, Write write) {
  const OutputRun run = start_output(out);
  try {
    write();
  } catch (const std::exception& e) {
    try {
      const auto earlier = jam::analysis::earlier_output(run.out, run.earlier);
      jam::analysis::write_output_manifest(run.out, run.since, earlier.unchanged);
    } catch (const std::exception&) {  // the manifest listing the earlier files stays
    }
    throw std::runtime_error(std::string(e.what()) + " (nothing of the earlier analysis in " + out +
                             " was removed; its files that this one had not yet " +
                             "replaced are still there)");
  }
  finish_output(run);
}

// The single-store report: report.md, report.json, tables and figures.
void report(const std::string& store_path, const std::vector<std::string>& merged,
            const std::vector<std::string>& exports, const std::string& out) {
  const jam::campaign::StoreReader store(store_path);
  std::vector<std::unique_ptr<jam::campaign::StoreReader>> readers;
  std::vector<const jam::campaign::StoreReader*> others;
  for (const auto& path : merged) {  // every store opens before anything is written
    readers.push_back(std::make_unique<jam::campaign::StoreReader>(path));
    others.push_back(readers.back().get());
  }
  const auto specimens = read_exports(store, exports);
  const jam::analysis::CampaignAnalysis analysis = jam::analysis::analyse_campaign(store, others);
  std::vector<std::string> notes, figures;
  write_output(out, [&] {
    export_specimens(specimens, out);
    figures = jam::analysis::write_figures(analysis, out, notes);
    jam::analysis::write_report_files(analysis, out, figures);
  });
  for (const auto& note : notes) {
    std::cout << "jamanalyze: " << note << "\n";
  }
  for (const auto& missing : analysis.missing) {
    std::cout << "jamanalyze: missing: " << missing << "\n";
  }
  std::cout << "jamanalyze: " << analysis.done << " of " << analysis.jobs << " jobs analysed; "
            << figures.size() << " figures; report in " << out << "/report.md and " << out
            << "/report.json" << std::endl;
}

std::string shown(double x, const char* format) {
  if (!std::isfinite(x)) {
    return "-";
  }
  char text[32];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

// One line per store (its cost), then one line per answer: the reference's value and each
// candidate's error ± its statistical error, "!" when significant, "P" on the Pareto front.
void print_comparison(const jam::analysis::Comparison& c) {
  for (const auto& s : c.stores) {
    std::cout << "jamanalyze: " << (s.reference ? "reference " : "candidate ") << s.label << " ("
              << s.path << "): " << s.done << " of " << s.jobs << " jobs done, "
              << shown(s.cost.particle_steps, "%.4g") << " particle-steps, "
              << shown(s.cost.worker_seconds, "%.1f") << " worker-seconds, cost "
              << shown(s.cost.core_seconds, "%.1f") << " core-seconds\n";
  }
  for (const auto& note : c.notes) {
    std::cout << "jamanalyze: " << note << "\n";
  }
  for (std::size_t k = 0; k < c.stores.front().answers.size(); ++k) {
    const auto& ref = c.stores.front().answers[k];
    std::cout << "jamanalyze: " << ref.answer.name << " = " << shown(ref.answer.value, "%.5g")
              << " ± " << shown(ref.answer.stat_error, "%.2g") << (ref.pareto ? " P" : "");
    for (std::size_t s = 1; s < c.stores.size(); ++s) {
      const auto& a = c.stores[s].answers[k];
      std::cout << "; " << c.stores[s].label << ": " << shown(a.error, "%+.3g") << " ± "
                << shown(a.error_stat, "%.2g")
                << (a.pairs ? " (n " + std::to_string(a.pairs) + ")" : "")
                << (a.significant.value_or(false) ? " !" : "") << (a.pareto ? " P" : "");
    }
    std::cout << "\n";
  }
}

// The comparison of stores[1..] with stores[0]: compare.csv, .json, .md and the figure.
void compare(const std::vector<std::string>& paths, const std::string& out,
             std::optional<double> throughput) {
  std::vector<std::unique_ptr<jam::campaign::StoreReader>> readers;
  for (const auto& path : paths) {  // every store opens before anything is written
    readers.push_back(std::make_unique<jam::campaign::StoreReader>(path));
  }
  std::vector<jam::analysis::AnalysedStore> stores;
  for (const auto& store : readers) {
    stores.push_back(jam::analysis::analyse_store(*store, throughput));
  }
  const jam::analysis::Comparison comparison = jam::analysis::compare_stores(stores, throughput);
  std::vector<std::string> notes;
  std::optional<std::string> figure;
  write_output(out, [&] {
    figure = jam::analysis::write_comparison_figure(comparison, out, notes);
    jam::analysis::write_comparison_files(comparison, out, figure);
  });
  print_comparison(comparison);
  for (const auto& note : notes) {
    std::cout << "jamanalyze: " << note << "\n";
  }
  std::cout << "jamanalyze: " << stores.size() - 1
            << (stores.size() == 2 ? " candidate" : " candidates") << " compared; " << out
            << "/compare.md, compare.csv, compare.json" << (figure ? ", " + *figure : std::string())
            << std::endl;
}

}  // namespace

// What each exit status means (--help shows it).
constexpr const char* exit_statuses =
    "0 written; 2 bad input or a failed analysis (a store that does not open, an --export "
    "that names no saved specimen, an --out that holds a campaign's files: nothing written or "
    "removed; an --out inside a store's .jobs folder; a write that fails, on a full disk say) "
    "or a command-line error.\nOnce every file is written, the files an earlier jamanalyze "
    "wrote into --out that this one did not write again and that are still as it wrote them "
    "(its jamanalyze-manifest.txt lists their sizes and checksums) are removed; nothing else is, "
    "and nothing at all when writing fails.";

int main(int argc, char** argv) {
  CLI::App app{
      "jamanalyze: jamming densities, critical states and failure envelopes of a store; with "
      "--compare, the error of each answer of candidate stores against a reference store and "
      "its cost"};
  jam::cli::describe_program(app, jam::core::version_text("jamanalyze"), exit_statuses);
  std::string store_path, out = "analysis";
  auto* store_option = app.add_option("store", store_path, "campaign store (HDF5)");
  std::vector<std::string> exports, compared, merged;
  double throughput = 0.0;
  app.add_option("--out", out,
                 "output folder (report.json, report.md, tables/, figures/; with --compare "
                 "compare.csv, compare.json, compare.md, figures/compare.png)")
      ->capture_default_str();
  auto* export_option =
      app.add_option("--export", exports,
                     "SET/INDEX/SPECIMEN: also write that saved specimen as OUT/specimens/"
                     "SET.INDEX.SPECIMEN.vtu, .box.vtu and .contacts.vtu (ParaView), .h5md "
                     "(MDAnalysis), .dump (OVITO, LAMMPS read_dump), .contacts.dump (LAMMPS "
                     "dump local) and .data (LAMMPS read_data); "
                     "repeatable (several: also specimens.pvd)");
  auto* with_option = app.add_option(
      "--with", merged,
      "STORE.h5: analyse this store's jobs together with those of STORE (a study split into "
      "campaigns, e.g. compression tests in one and shear tests in another, of the same grains; "
      "no job, set and index, in two stores); repeatable");
  auto* compare_option =
      app.add_option("--compare", compared,
                     "REF.h5 CAND.h5 [CAND.h5 ...]: the error of each answer of each candidate "
                     "store against the reference store, against its cost")
          ->expected(2, std::numeric_limits<int>::max())
          ->excludes(store_option)
          ->excludes(export_option)
          ->excludes(with_option);
  auto* throughput_option =
      app.add_option("--throughput", throughput,
                     "particle-steps per second of one core: cost = particle-steps / throughput "
                     "(default: the stores' summed wall seconds)")
          ->check(
              [](const std::string& text) {
                const double x = std::strtod(text.c_str(), nullptr);
                return std::isfinite(x) && x > 0.0
                           ? std::string()
                           : "expected a positive number of particle-steps per second, got " + text;
              },
              "POSITIVE")
          ->needs(compare_option);
  if (const auto status = jam::cli::parse_command_line(app, argc, argv)) {
    return *status;
  }
  try {
    if (!compared.empty()) {
      compare(compared, out,
              throughput_option->count() > 0 ? std::optional<double>(throughput) : std::nullopt);
    } else if (!store_path.empty()) {
      report(store_path, merged, exports, out);
    } else {
      throw std::invalid_argument("a store (STORE --out DIR) or --compare REF CAND ... needed");
    }
  } catch (const std::exception& e) {
    std::cerr << "jamanalyze: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
