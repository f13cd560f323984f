/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)

   Material file parser
------------------------------------------------------------------------- */

#include "mca_material.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <sys/stat.h>

using namespace MCA;

std::string MCA::without_byte_order_mark(const std::string &text)
{
  static const std::string BOM = "\xEF\xBB\xBF";
  return text.compare(0, BOM.size(), BOM) == 0 ? text.substr(BOM.size()) : text;
}

void MCA::parse_hardening_table(const std::string &text, Hardening &h)
{
  std::istringstream input(without_byte_order_mark(text));
  std::string raw;
  int lineno = 0;
  h.strain.clear();
  h.stress.clear();
  while (std::getline(input, raw)) {
    ++lineno;
    std::istringstream words(raw.substr(0, raw.find('#')));
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) continue;
    if (w.size() != 2)
      throw MaterialError("hardening table line " + std::to_string(lineno) +
                          ": expected 'strain stress'");
    double e, sy;
    try {
      e = std::stod(w[0]);
      sy = std::stod(w[1]);
    } catch (std::exception &) {
      throw MaterialError("hardening table line " + std::to_string(lineno) + ": not a number");
    }
    if (h.strain.empty() && e != 0.0)
      throw MaterialError("hardening table must start at plastic strain 0");
    if (!h.strain.empty() && e <= h.strain.back())
      throw MaterialError("hardening table line " + std::to_string(lineno) +
                          ": plastic strain must increase strictly (not monotonic)");
    if (sy <= 0.0 || (!h.stress.empty() && sy < h.stress.back()))
      throw MaterialError("hardening table line " + std::to_string(lineno) +
                          ": yield stress must be > 0 and must not decrease");
    h.strain.push_back(e);
    h.stress.push_back(sy);
  }
  if (h.strain.size() < 2) throw MaterialError("hardening table needs at least two rows");
  h.law = Hardening::TABLE;
  h.yield0 = h.stress.front();
}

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

bool MCA::is_regular_file(const std::string &path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool MCA::read_text_file(const std::string &path, std::string &text)
{
  // a directory, a device (/dev/zero has no end) or a pipe is no table
  if (!is_regular_file(path)) return false;
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream buf;
  buf << in.rdbuf();
  text = buf.str();
  return true;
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

// The fracture, friction and bond/form keywords, shared by material and interface blocks.
// Returns false if w[0] is none of them.
bool parse_contact_keyword(const std::vector<std::string> &w, int line, FractureCriterion &fracture,
                           FrictionLaw &friction, BondForming &forming, bool interface)
{
  auto positive = [&](std::size_t k, const char *what) {
    const double v = number(w[k], line, w[0] + " " + w[1]);
    if (v <= 0.0) fail(line, std::string(what) + " must be > 0, got " + w[k]);
    return v;
  };
  if (w[0] == "fracture") {
    if (fracture.kind != FractureCriterion::NONE)
      fail(line, "a block takes one fracture criterion");
    // an optional fracture energy at the end: the bonds soften instead of breaking at once
    if (w.size() >= 2 && w[w.size() - 2] == "energy") {
      fracture.energy = positive(w.size() - 1, "fracture energy");
      std::vector<std::string> criterion(w.begin(), w.end() - 2);
      if (std::find(criterion.begin(), criterion.end(), "energy") != criterion.end())
        fail(line, "a fracture line takes one 'energy GF'");
      FractureCriterion parsed;
      parse_contact_keyword(criterion, line, parsed, friction, forming, interface);
      parsed.energy = fracture.energy;
      fracture = parsed;
      return true;
    }
    if (w.size() < 2)
      fail(line,
           "expected 'fracture mises SC', 'fracture drucker ST SC' or 'fracture normal SN TS'");
    if (w[1] == "mises" && w.size() == 3) {
      fracture.kind = FractureCriterion::MISES;
      fracture.tensile = positive(2, "Huber-Mises strength");
    } else if (w[1] == "drucker" && w.size() == 4) {
      fracture.kind = FractureCriterion::DRUCKER;
      fracture.tensile = positive(2, "Drucker-Prager tensile strength");
      fracture.compressive = positive(3, "Drucker-Prager compressive strength");
      if (fracture.compressive < fracture.tensile)
        fail(line, "Drucker-Prager compressive strength must not be below the tensile strength");
    } else if (w[1] == "normal" && w.size() == 4) {
      fracture.kind = FractureCriterion::NORMAL;
      fracture.tensile = positive(2, "normal strength");
      fracture.shear = positive(3, "shear strength");
    } else {
      fail(line,
           "unknown fracture criterion '" + w[1] +
               "' or wrong number of values (mises SC, "
               "drucker ST SC, normal SN TS, each with an optional 'energy GF' at the end)");
    }
    return true;
  }
  if (w[0] == "friction") {
    if (friction.kind != FrictionLaw::NONE) fail(line, "a block takes one friction law");
    if (w.size() < 2)
      fail(line, "expected 'friction coulomb MU' or 'friction dieterich MU0 A B V0 DC'");
    if (w[1] == "coulomb" && w.size() == 3) {
      friction.kind = FrictionLaw::COULOMB;
      friction.mu = number(w[2], line, "friction coulomb");
      if (friction.mu < 0.0) fail(line, "friction coefficient must be >= 0, got " + w[2]);
    } else if (w[1] == "dieterich" && w.size() == 7) {
      friction.kind = FrictionLaw::DIETERICH;
      friction.mu = number(w[2], line, "friction dieterich MU0");
      if (friction.mu < 0.0) fail(line, "friction coefficient MU0 must be >= 0, got " + w[2]);
      friction.a = positive(3, "rate parameter A");
      friction.b = number(w[4], line, "friction dieterich B");
      if (friction.b < 0.0) fail(line, "state parameter B must be >= 0, got " + w[4]);
      friction.v0 = positive(5, "reference slip rate V0");
      friction.dc = positive(6, "critical slip distance DC");
    } else {
      fail(line,
           "unknown friction law '" + w[1] +
               "' or wrong number of values (coulomb MU, "
               "dieterich MU0 A B V0 DC)");
    }
    return true;
  }
  if (w[0] == "bond/form") {
    if (forming.given) fail(line, "a block takes one bond/form line");
    forming.given = true;
    if (interface && w.size() == 2 && w[1] == "no") return true;
    if (w.size() != 4)
      fail(line,
           std::string("expected 'bond/form PRESSURE TIME VSLIP'") +
               (interface ? " or 'bond/form no'" : ""));
    forming.enabled = true;
    forming.pressure = number(w[1], line, "bond/form PRESSURE");
    forming.time = number(w[2], line, "bond/form TIME");
    forming.slip_rate = number(w[3], line, "bond/form VSLIP");
    if (forming.pressure < 0.0 || forming.time < 0.0 || forming.slip_rate < 0.0)
      fail(line, "bond/form PRESSURE, TIME and VSLIP must be >= 0");
    return true;
  }
  return false;
}

// Elastic keywords as given, resolved into K and G once the block is complete.
struct ElasticInput {
  std::map<std::string, double> given;
  int line = 0;
};

void resolve_elastic(Material &m, const ElasticInput &in)
{
  if (m.plasticity.law != Hardening::PERFECT && m.plasticity.yield0 <= 0.0)
    fail(in.line, "material " + m.name + ": hardening needs a 'yield' stress");
  auto has = [&](const char *k) {
    return in.given.count(k) > 0;
  };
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

MaterialLibrary MCA::parse_materials(const std::string &text, const std::string &directory,
                                     const FileReader &read_file)
{
  MaterialLibrary lib;
  std::istringstream input(without_byte_order_mark(text));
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
      lib.interfaces.push_back(Interface{});
      lib.interfaces.back().a = w[1];
      lib.interfaces.back().b = w[2];
      block = INTERFACE;
    } else if (block == MATERIAL) {
      Material &m = lib.materials.back();
      if (w[0] == "hardening") {
        if (w.size() < 2)
          fail(lineno,
               "expected 'hardening linear H', 'hardening ludwik K n' or 'hardening table FILE'");
        Hardening &h = m.plasticity;
        if (w[1] == "linear" && w.size() == 3) {
          h.law = Hardening::LINEAR;
          h.modulus = number(w[2], lineno, "hardening linear");
          if (h.modulus < 0.0) fail(lineno, "hardening modulus must be >= 0");
        } else if (w[1] == "ludwik" && w.size() == 4) {
          h.law = Hardening::LUDWIK;
          h.strength = number(w[2], lineno, "hardening ludwik K");
          h.exponent = number(w[3], lineno, "hardening ludwik n");
          if (h.strength < 0.0 || h.exponent <= 0.0)
            fail(lineno, "ludwik hardening needs K >= 0 and n > 0");
        } else if (w[1] == "table" && w.size() == 3) {
          const std::string path =
              (w[2].front() == '/' || directory.empty()) ? w[2] : directory + "/" + w[2];
          std::string table;
          if (!read_file(path, table))
            fail(lineno,
                 "cannot open hardening table " + path + " (it must be a readable regular file)");
          const double given = h.yield0;
          try {
            parse_hardening_table(table, h);
          } catch (MaterialError &e) {
            fail(lineno, std::string(e.what()) + " (" + path + ")");
          }
          if (given > 0.0) fail(lineno, "a hardening table gives the yield stress: drop 'yield'");
        } else {
          fail(lineno, "unknown hardening law '" + w[1] + "' or wrong number of values");
        }
        continue;
      }
      if (parse_contact_keyword(w, lineno, m.fracture, m.friction, m.forming, false)) continue;
      if (w.size() != 2) fail(lineno, "expected 'keyword value' in material " + m.name);
      const double v = number(w[1], lineno, w[0]);
      if (w[0] == "yield") {
        if (v <= 0.0) fail(lineno, "yield stress must be > 0");
        if (m.plasticity.law == Hardening::TABLE)
          fail(lineno, "a hardening table gives the yield stress: drop 'yield'");
        m.plasticity.yield0 = v;
      } else if (w[0] == "density")
        lib.materials.back().density = v;
      else if (w[0] == "E" || w[0] == "nu" || w[0] == "K" || w[0] == "G")
        elastic.given[w[0]] = v;
      else
        fail(lineno, "unknown material keyword '" + w[0] + "'");
    } else if (block == INTERFACE) {
      Interface &f = lib.interfaces.back();
      if (parse_contact_keyword(w, lineno, f.fracture, f.friction, f.forming, true)) continue;
      if (w.size() != 2) fail(lineno, "expected 'keyword value' in interface");
      if (w[0] == "bonded") {
        if (w[1] == "yes")
          f.bonded = true;
        else if (w[1] == "no")
          f.bonded = false;
        else
          fail(lineno, "expected 'bonded yes' or 'bonded no'");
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
