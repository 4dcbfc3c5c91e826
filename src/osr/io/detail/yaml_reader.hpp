#pragma once
// Typed access to a YAML tree that reports every problem as an InputError naming the file
// and the dotted key path ("cameras.left.camera_matrix.data").

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

namespace osr::io::detail {

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path);

  // Parses text (as a file named `file`); throws InputError on a syntax error.
  static YamlNode parse(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  YamlNode child(const std::string& key) const;  // required mapping entry
  double number(const std::string& key) const;   // required finite number
  double number_or(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;  // required number > 0
  long long integer(const std::string& key) const;
  long long integer_in(const std::string& key, long long min, long long max) const;  // required
  std::string text(const std::string& key) const;
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  std::vector<double> numbers_any(const std::string& key) const;  // a list of any length
  Eigen::Vector3d vector3(const std::string& key) const;
  // A ROS/OpenCV matrix {rows: R, cols: C, data: [...]}; checks rows, cols and data size.
  std::vector<double> matrix(const std::string& key, int rows, int cols) const;

  // Fails on the first key of this mapping not in `known` (a misspelt key is not ignored).
  void only_keys(std::initializer_list<const char*> known) const;

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace osr::io::detail
