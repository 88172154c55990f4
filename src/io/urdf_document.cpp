#include "urdf_document.hpp"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>

#include "eom/core/error.hpp"

namespace eom {
namespace {

// TinyXML parses elements recursively: refuse deep nesting before it does.
// URDF needs four levels (robot, link, inertial, mass); 100 is generous.
constexpr int kMaxXmlDepth = 100;

void check_depth(const std::string& text, const std::string& path) {
  int depth = 0, line = 1;
  const auto skip_to = [&](std::size_t& i, const char* end) {
    const std::size_t at = text.find(end, i);
    const std::size_t stop = at == std::string::npos ? text.size() : at + std::strlen(end);
    for (; i < stop; ++i) line += text[i] == '\n';
  };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c != '<') {
      line += c == '\n';
      ++i;
    } else if (text.compare(i, 4, "<!--") == 0) {
      skip_to(i, "-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      skip_to(i, "]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      skip_to(i, "?>");
    } else if (text.compare(i, 2, "<!") == 0 || text.compare(i, 2, "</") == 0) {
      if (text[i + 1] == '/') --depth;
      skip_to(i, ">");
    } else {
      // a start tag: to its '>', outside quoted attribute values
      const int start_line = line;
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < text.size() && (quote || text[j] != '>'); ++j) {
        line += text[j] == '\n';
        if (quote) {
          if (text[j] == quote) quote = 0;
        } else if (text[j] == '"' || text[j] == '\'') {
          quote = text[j];
        }
      }
      if (j >= text.size() || text[j - 1] != '/') ++depth;
      if (depth > kMaxXmlDepth) {
        throw InputError({path, start_line}, "malformed URDF: elements nested more than " +
                                                 std::to_string(kMaxXmlDepth) + " levels deep");
      }
      i = j + 1;
    }
  }
}

// urdfdom reads "1.x" as 1 without a word: every numeric attribute must be
// finite numbers.
const std::set<std::string>& numeric_attributes() {
  static const std::set<std::string> names = {"value", "xyz",    "rpy",    "ixx",      "ixy",        "ixz",
                                              "iyy",   "iyz",    "izz",    "lower",    "upper",      "effort",
                                              "velocity", "damping", "friction", "multiplier", "offset"};
  return names;
}

void check_numbers(const TiXmlElement& e, const std::string& path) {
  for (const TiXmlAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (numeric_attributes().count(a->Name()) == 0) continue;
    std::istringstream words(a->ValueStr());
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size() || !std::isfinite(v)) {
        const auto shorten = [](const std::string& t) { return t.size() > 40 ? t.substr(0, 40) + "..." : t; };
        throw InputError({path, e.Row()}, "'" + shorten(word) + "' in " + a->Name() + "=\"" + shorten(a->ValueStr()) +
                                              "\" of <" + e.ValueStr() + "> is not a finite number");
      }
    }
  }
}

// Elements URDF allows once in their parent; urdfdom reads the first and
// drops the rest silently.
void check_single(const TiXmlElement& e, const std::string& what, const std::vector<const char*>& tags,
                  const std::string& path) {
  for (const char* tag : tags) {
    const TiXmlElement* first = e.FirstChildElement(tag);
    if (first == nullptr) continue;
    if (const TiXmlElement* second = first->NextSiblingElement(tag)) {
      throw InputError({path, second->Row()}, what + " has a second <" + tag + ">; URDF allows one (line " +
                                                  std::to_string(first->Row()) + " has the first)");
    }
  }
}

std::string attribute(const TiXmlElement* e, const char* name) {
  const char* v = e != nullptr ? e->Attribute(name) : nullptr;
  return v != nullptr ? v : "";
}

void check_link(const TiXmlElement& link, const std::string& name, const std::string& path) {
  const std::string what = "link '" + name + "'";
  check_single(link, what, {"inertial"}, path);
  const TiXmlElement* inertial = link.FirstChildElement("inertial");
  if (inertial == nullptr) return;
  check_single(*inertial, "the <inertial> of " + what, {"mass", "origin", "inertia"}, path);
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (mass == nullptr) throw InputError({path, inertial->Row()}, "the <inertial> of " + what + " has no <mass>");
  if (attribute(mass, "value").find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError({path, mass->Row()}, "<mass> of " + what + " has no value (write <mass value=\"...\"/>)");
  }
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  if (inertia == nullptr) throw InputError({path, inertial->Row()}, "the <inertial> of " + what + " has no <inertia>");
  for (const char* k : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
    if (attribute(inertia, k).find_first_not_of(" \t\r\n") == std::string::npos) {
      throw InputError({path, inertia->Row()}, "<inertia> of " + what + " has no " + k + " (URDF needs all six entries)");
    }
  }
}

void check_joint(const TiXmlElement& joint, const std::string& name, const std::string& path) {
  const std::string what = "joint '" + name + "'";
  check_single(joint, what, {"parent", "child", "origin", "axis", "limit", "mimic", "dynamics"}, path);
  const std::string parent = attribute(joint.FirstChildElement("parent"), "link");
  const std::string child = attribute(joint.FirstChildElement("child"), "link");
  if (!parent.empty() && parent == child) {
    throw InputError({path, joint.Row()}, what + " attaches link '" + child + "' to itself");
  }
  const TiXmlElement* limit = joint.FirstChildElement("limit");
  const std::string type = attribute(&joint, "type");
  if (limit != nullptr && (type == "revolute" || type == "prismatic")) {
    const std::string lower = attribute(limit, "lower"), upper = attribute(limit, "upper");
    const double lo = lower.empty() ? 0 : std::strtod(lower.c_str(), nullptr);
    const double hi = upper.empty() ? 0 : std::strtod(upper.c_str(), nullptr);
    if (lo > hi) {
      throw InputError({path, limit->Row()}, what + ": lower limit " + lower + " is above upper limit " +
                                                 (upper.empty() ? "0 (the default)" : upper));
    }
  }
}

UrdfRpy rpy_of(const TiXmlElement& origin) {
  UrdfRpy out;
  out.line = origin.Row();
  std::istringstream words(attribute(&origin, "rpy"));
  for (std::string w; words >> w;) out.words.push_back(w);
  return out;
}

void check_all_numbers(const TiXmlElement& root, const std::string& path) {
  std::vector<const TiXmlElement*> stack = {&root};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    check_numbers(*e, path);
    for (const TiXmlElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) stack.push_back(c);
  }
}

}  // namespace

UrdfLines check_urdf_document(const std::string& text, const std::string& path) {
  check_depth(text, path);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    throw InputError({path, doc.ErrorRow() > 0 ? doc.ErrorRow() : 0},
                     std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw InputError({path, robot != nullptr ? robot->Row() : 0}, "malformed URDF: the root element must be <robot>");
  }
  check_all_numbers(*robot, path);
  UrdfLines lines;
  lines.robot = robot->Row();
  for (const TiXmlElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const bool is_link = e->ValueStr() == "link";
    if (!is_link && e->ValueStr() != "joint") continue;
    const std::string name = attribute(e, "name");
    if (name.empty()) throw InputError({path, e->Row()}, "malformed URDF: <" + e->ValueStr() + "> has no name");
    auto& table = is_link ? lines.link : lines.joint;
    const auto [it, added] = table.emplace(name, e->Row());
    if (!added) {
      throw InputError({path, e->Row()}, e->ValueStr() + " name '" + name + "' is used twice (first at line " +
                                             std::to_string(it->second) + ")");
    }
    if (is_link) {
      check_link(*e, name, path);
      const TiXmlElement* inertial = e->FirstChildElement("inertial");
      if (const TiXmlElement* origin = inertial ? inertial->FirstChildElement("origin") : nullptr) {
        lines.inertial_rpy[name] = rpy_of(*origin);
      }
    } else {
      check_joint(*e, name, path);
      if (const TiXmlElement* origin = e->FirstChildElement("origin")) lines.joint_rpy[name] = rpy_of(*origin);
    }
  }
  return lines;
}

}  // namespace eom
