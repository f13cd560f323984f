/* ----------------------------------------------------------------------
   MCA package for LAMMPS: material file parser
------------------------------------------------------------------------- */

#include "mca_material.h"

#include <cmath>
#include <map>
#include <sstream>

using namespace MCA;

const Material *MaterialLibrary::find(const std::string &name) const
{
  for (const auto &m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

const Interface *MaterialLibrary::find_interface(const std::string &a, const std::string &b) const
{
  for (const auto &f : interfaces)
    if ((f.a == a && f.b == b) || (f.a == b && f.b == a)) return &f;
  return nullptr;
}

namespace {

[[noreturn]] void fail(int line, const std::string &what)
{
  throw MaterialError("line " + std::to_string(line) + ": " + what);
}

double number(const std::string &word, int line, const std::string &key)
{
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(word, &used);
  } catch (std::exception &) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(v))
    fail(line, "expected a number for '" + key + "', got '" + word + "'");
  return v;
}

// Elastic keywords as given, resolved into K and G once the block is complete.
struct ElasticInput {
  std::map<std::string, double> given;
  int line = 0;
};

void resolve_elastic(Material &m, const ElasticInput &in)
{
  auto has = [&](const char *k) { return in.given.count(k) > 0; };
  const std::string where = "material " + m.name + ": ";
  if (m.density <= 0.0) fail(in.line, where + "density must be given and > 0");
  if (has("E") && has("nu") && !has("K") && !has("G")) {
    const double E = in.given.at("E"), nu = in.given.at("nu");
    if (E <= 0.0) fail(in.line, where + "E must be > 0");
    if (!(nu > -1.0 && nu < 0.5)) fail(in.line, where + "nu must be in (-1, 0.5)");
    m.K = E / (3.0 * (1.0 - 2.0 * nu));
    m.G = E / (2.0 * (1.0 + nu));
  } else if (has("K") && has("G") && !has("E") && !has("nu")) {
    m.K = in.given.at("K");
    m.G = in.given.at("G");
    if (m.K <= 0.0 || m.G <= 0.0) fail(in.line, where + "K and G must be > 0");
  } else {
    fail(in.line, where + "give the elastic constants as either 'E' and 'nu' or 'K' and 'G'");
  }
}

}    // namespace

MaterialLibrary MCA::parse_materials(const std::string &text)
{
  MaterialLibrary lib;
  std::istringstream input(text);
  std::string raw;
  int lineno = 0;
  enum { NONE, MATERIAL, INTERFACE } block = NONE;
  ElasticInput elastic;

  auto close_block = [&]() {
    if (block == MATERIAL) resolve_elastic(lib.materials.back(), elastic);
    block = NONE;
  };

  while (std::getline(input, raw)) {
    ++lineno;
    const auto hash = raw.find('#');
    std::istringstream words(raw.substr(0, hash));
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty() || w[0] == "UNITS:") continue;

    if (w[0] == "material") {
      close_block();
      if (w.size() != 2) fail(lineno, "expected 'material NAME'");
      if (lib.find(w[1])) fail(lineno, "material " + w[1] + " is defined twice");
      lib.materials.push_back(Material{});
      lib.materials.back().name = w[1];
      elastic = ElasticInput{};
      elastic.line = lineno;
      block = MATERIAL;
    } else if (w[0] == "interface") {
      close_block();
      if (w.size() != 3) fail(lineno, "expected 'interface NAME1 NAME2'");
      if (lib.find_interface(w[1], w[2]))
        fail(lineno, "interface " + w[1] + " " + w[2] + " is defined twice");
      lib.interfaces.push_back(Interface{w[1], w[2], true});
      block = INTERFACE;
    } else if (block == MATERIAL) {
      if (w.size() != 2) fail(lineno, "expected 'keyword value' in material " + lib.materials.back().name);
      const double v = number(w[1], lineno, w[0]);
      if (w[0] == "density")
        lib.materials.back().density = v;
      else if (w[0] == "E" || w[0] == "nu" || w[0] == "K" || w[0] == "G")
        elastic.given[w[0]] = v;
      else
        fail(lineno, "unknown material keyword '" + w[0] + "'");
    } else if (block == INTERFACE) {
      if (w.size() != 2) fail(lineno, "expected 'keyword value' in interface");
      if (w[0] == "bonded") {
        if (w[1] == "yes") lib.interfaces.back().bonded = true;
        else if (w[1] == "no") lib.interfaces.back().bonded = false;
        else fail(lineno, "expected 'bonded yes' or 'bonded no'");
      } else {
        fail(lineno, "unknown interface keyword '" + w[0] + "'");
      }
    } else {
      fail(lineno, "'" + w[0] + "' outside a material or interface block");
    }
  }
  close_block();
  for (const auto &f : lib.interfaces)
    for (const auto *name : {&f.a, &f.b})
      if (!lib.find(*name)) throw MaterialError("interface names unknown material " + *name);
  if (lib.materials.empty()) throw MaterialError("no material defined");
  return lib;
}
