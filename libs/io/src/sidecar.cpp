#include <bbx/io/sidecar.hpp>

namespace bbx::io {

std::string default_sidecar_path(const std::string& output_path) {
  if (output_path == "-") return {};
  const std::string suffix = ".csv";
  if (output_path.size() > suffix.size() && output_path.ends_with(suffix))
    return output_path.substr(0, output_path.size() - suffix.size()) + ".json";
  return output_path + ".json";
}

}  // namespace bbx::io
