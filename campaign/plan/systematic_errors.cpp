#include "plan/systematic_errors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jam::campaign {

namespace {

[[noreturn]] void refuse(const std::string& file, const std::string& path,
                         const std::string& expected) {
  throw std::invalid_argument(file + ": systematic_errors" + path + ": expected " + expected);
}

std::string text(const nlohmann::json& object, const std::string& key, const std::string& file,
                 const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string() || it->get<std::string>().empty()) {
    refuse(file, path + "." + key, "a non-empty text");
  }
  return it->get<std::string>();
}

void only_keys(const nlohmann::json& object, const std::vector<std::string>& allowed,
               const std::string& file, const std::string& path) {
  if (!object.is_object()) {
    refuse(file, path, "an object");
  }
  for (const auto& [key, value] : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) {
        list += (list.empty() ? "" : ", ") + a;
      }
      refuse(file, path + "." + key, "one of " + list + " (unknown key)");
    }
  }
}

}  // namespace

const std::vector<std::string>& answer_names() {
  static const std::vector<std::string> names = {
      "phi_jm", "phi_jm_minimal", "phi_j_0.5233", "phi_j_0.5762",         "friction_angle_deg",
      "M_b0",   "M_b0.5",         "M_b1",         "csl_signed_mean_dphi", "liquefied_fraction"};
  return names;
}

SystematicErrors read_systematic_errors(const nlohmann::json& object, const std::string& file) {
  only_keys(object, {"source", "answers"}, file, "");
  SystematicErrors out;
  out.source = text(object, "source", file, "");
  if (!object.contains("answers")) {
    refuse(file, ".answers", "an object of answers");
  }
  const nlohmann::json& answers = object.at("answers");
  only_keys(answers, answer_names(), file, ".answers");
  for (const auto& [name, entry] : answers.items()) {
    const std::string path = ".answers." + name;
    only_keys(entry, {"value", "uncertainty", "basis"}, file, path);
    const auto value = entry.find("value");
    if (value == entry.end() || !value->is_number() || !std::isfinite(value->get<double>())) {
      refuse(file, path + ".value", "a finite number (the answer's unit)");
    }
    SystematicError error;
    error.value = value->get<double>();
    if (const auto u = entry.find("uncertainty"); u != entry.end()) {
      if (!u->is_number() || !std::isfinite(u->get<double>()) || u->get<double>() < 0.0) {
        refuse(file, path + ".uncertainty", "a finite number >= 0 (the answer's unit)");
      }
      error.uncertainty = u->get<double>();
    }
    error.basis = text(entry, "basis", file, path);
    out.answers[name] = error;
  }
  return out;
}

}  // namespace jam::campaign
