#include "io/state_file.hpp"

#include <stdexcept>

#include "io/field_file.hpp"

namespace jam::core {

void write_state_file(const std::string& path, State state) {
  FieldFileWriter writer;
  state.visit(writer);
  writer.write(path);
}

State read_state_file(const std::string& path) {
  FieldFileReader reader(path);
  State state;
  state.visit(reader);
  try {
    state.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return state;
}

}  // namespace jam::core
