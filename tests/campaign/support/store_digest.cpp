/// @file
/// store_digest STORE.h5 [--row-format N]: one line per job with a hash of its rows and of each
/// saved specimen's every field, so that two stores can be compared bit for bit with diff (wall
/// times and ranks, which legitimately differ, are left out). --row-format N hashes only the
/// columns rows of that format have, so that a store made before a column was added compares
/// with one made after (core/protocol/row.hpp).

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "plan/content_hash.hpp"
#include "store/store_reader.hpp"

namespace {

class Bytes {
 public:
  template <class T>
  void append(const T* data, std::size_t n) {
    const auto* p = reinterpret_cast<const char*>(data);
    bytes_.append(p, n * sizeof(T));
  }
  void operator()(const std::string& name, bool& x) { field(name, &x, 1); }
  void operator()(const std::string& name, double& x) { field(name, &x, 1); }
  void operator()(const std::string& name, std::int64_t& x) { field(name, &x, 1); }
  void operator()(const std::string& name, Eigen::Vector3d& x) { field(name, x.data(), 3); }
  void operator()(const std::string& name, Eigen::VectorXd& x) {
    field(name, x.data(), static_cast<std::size_t>(x.size()));
  }
  void operator()(const std::string& name, Eigen::Matrix3Xd& x) {
    field(name, x.data(), static_cast<std::size_t>(x.size()));
  }
  template <class T>
  void operator()(const std::string& name, std::vector<T>& x) {
    field(name, x.data(), x.size());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  template <class T>
  void field(const std::string& name, const T* data, std::size_t n) {
    bytes_ += name;
    append(data, n);
  }
  std::string bytes_;
};

}  // namespace

int main(int argc, char** argv) {
  int row_format = jam::core::row_format_version;
  if (argc == 4 && std::strcmp(argv[2], "--row-format") == 0) {
    row_format = std::atoi(argv[3]);
  } else if (argc != 2) {
    std::cerr << "usage: store_digest STORE.h5 [--row-format N]\n";
    return 2;
  }
  try {
    const jam::campaign::StoreReader store(argv[1]);
    std::cout << "campaign " << store.campaign_name() << " " << store.campaign_hash() << "\n";
    for (const auto& job : store.jobs()) {
      std::cout << job.index << " " << job.hash << " " << jam::campaign::status_name(job.status);
      if (job.status == jam::campaign::JobStatus::done) {
        Bytes rows;
        for (const auto& r : store.rows(job)) {
          jam::core::visit_row_columns([&](const jam::core::RowColumn& c, auto field) {
            if (jam::core::column_in_format(c, row_format)) {
              rows.append(&field(r), 1);
            }
          });
        }
        std::cout << " rows " << store.rows(job).size() << " "
                  << jam::campaign::content_hash(rows.bytes()) << " steps " << job.steps;
        for (const auto& name : store.specimen_names(job)) {
          Bytes state;
          store.specimen(job, name).visit(state);
          std::cout << " " << name << " " << jam::campaign::content_hash(state.bytes());
        }
      } else if (job.status == jam::campaign::JobStatus::failed) {
        std::cout << " " << job.failure;
      }
      std::cout << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "store_digest: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
