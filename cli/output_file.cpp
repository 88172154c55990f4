#include "output_file.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>

#include "eom/io/error.hpp"

namespace eom::cli {

void write_output(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  const std::string temp = path + ".eom-partial";
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out) {
      std::remove(temp.c_str());
      throw InputError({path, 0}, "cannot write the output file");
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError({path, 0}, "cannot write the output file");
  }
}

}  // namespace eom::cli
