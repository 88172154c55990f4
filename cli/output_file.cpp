#include "output_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <utility>
#include <vector>

#include "eom/core/error.hpp"

namespace eom::cli {
namespace {

std::vector<std::pair<std::string, std::string>>& staged() {
  static std::vector<std::pair<std::string, std::string>> outputs;
  return outputs;
}

std::vector<std::string>& reports() {
  static std::vector<std::string> messages;
  return messages;
}

}  // namespace

void report_after_commit(const std::string& message) { reports().push_back(message); }

void write_output(const std::string& path, const std::string& text) {
  staged().emplace_back(path == "-" ? "" : path, text);
}

void commit_outputs() {
  std::vector<std::pair<std::string, std::string>> outputs = std::move(staged());
  staged().clear();
  std::vector<std::string> temporaries;
  const auto fail = [&](const std::string& path, const std::string& why = "cannot write the output file") {
    for (const std::string& t : temporaries) std::remove(t.c_str());
    throw InputError({path, 0}, why);
  };
  // what a rename cannot replace, found before any file is in place: all or none
  for (const auto& [path, text] : outputs) {
    std::error_code ec;
    if (!path.empty() && std::filesystem::is_directory(path, ec)) fail(path, "cannot write the output file: it is a directory");
  }
  for (const auto& [path, text] : outputs) {
    if (path.empty()) continue;
    const std::string temp = path + ".eom-partial";
    std::ofstream out(temp, std::ios::binary);
    if (out) temporaries.push_back(temp);
    out << text;
    out.close();
    if (!out) fail(path);
  }
  std::size_t k = 0;
  for (const auto& [path, text] : outputs) {
    if (path.empty()) continue;
    if (std::rename(temporaries[k].c_str(), path.c_str()) != 0) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<long>(k));
      fail(path);
    }
    ++k;
  }
  for (const auto& [path, text] : outputs) {
    if (path.empty()) std::cout << text;
  }
  std::cout.flush();
  for (const std::string& m : reports()) std::cerr << m << "\n";
  reports().clear();
}

}  // namespace eom::cli
