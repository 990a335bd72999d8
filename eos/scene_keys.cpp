#include "eos/scene_keys.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace foisph::eos {

using schema::Dimension;
using schema::ParameterReader;
using schema::ParameterSchema;
using schema::Range;
using D = Dimension;

const std::vector<std::string>& eos_types() {
  static const std::vector<std::string> types{"gruneisen", "tabulated", "polynomial", "ideal_gas"};
  return types;
}

const ParameterSchema& eos_schema(const std::string& type) {
  static const std::map<std::string, ParameterSchema> schemas = [] {
    std::map<std::string, ParameterSchema> m;
    const char* type_doc = "equation of state";
    {
      ParameterSchema p("[material.eos] type = \"gruneisen\"");
      p.required_string("type", eos_types(), type_doc)
          .required_real("C", D::speed, Range::positive(), "bulk sound speed (Us-up intercept)")
          .real("S1", D::dimensionless, 0.0, Range::non_negative(), "Us-up slope")
          .real("S2", D::dimensionless, 0.0, Range::non_negative(), "Us-up quadratic coefficient")
          .real("S3", D::dimensionless, 0.0, Range::non_negative(), "Us-up cubic coefficient")
          .real("gamma0", D::dimensionless, 0.0, Range::any(), "Grüneisen gamma")
          .real("a", D::dimensionless, 0.0, Range::any(), "first-order volume correction to gamma0");
      m.emplace("gruneisen", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"tabulated\"");
      p.required_string("type", eos_types(), type_doc)
          .optional_string("table", {"ice"}, "built-in table: \"ice\" (source Table A-2); or give rows")
          .custom("rows", schema::Presence::optional, "[[eps_v, p, K], ...]: eps_v = ln(V/V0) <= 0, p and K in Pa")
          .real("gamma", D::dimensionless, 0.0, Range::any(), "thermal coefficient (Eq. 33)");
      m.emplace("tabulated", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"polynomial\"");
      p.required_string("type", eos_types(), type_doc);
      for (const char* k : {"C0", "C1", "C2", "C3"})
        p.real(k, D::pressure, 0.0, Range::any(), std::string("coefficient ") + k + " (Eq. 34)");
      for (const char* k : {"C4", "C5", "C6"})
        p.real(k, D::dimensionless, 0.0, Range::any(), std::string("coefficient ") + k + " of E (Eq. 34)");
      m.emplace("polynomial", std::move(p));
    }
    {
      ParameterSchema p("[material.eos] type = \"ideal_gas\"");
      p.required_string("type", eos_types(), type_doc)
          .required_real("gamma", D::dimensionless, Range::above(1), "ratio of specific heats");
      m.emplace("ideal_gas", std::move(p));
    }
    return m;
  }();
  return schemas.at(type);
}

namespace {

const ParameterSchema& eos_type_schema() {
  static const ParameterSchema s = [] {
    ParameterSchema p("[material.eos]");
    p.required_string("type", eos_types(), "equation of state");
    return p;
  }();
  return s;
}

Eos read_tabulated(const ParameterReader& r, double rho0) {
  const auto table = r.optional_string("table");
  const toml::node* rows = r.node("rows");
  const double gamma = r.real("gamma");
  if (table && rows) r.fail_at("rows", "give either table = \"ice\" or rows in " + r.what() + ", not both");
  if (!table && !rows)
    r.fail_table("missing key 'table' or 'rows' in " + r.what() + " (table = \"ice\" or rows = [[eps_v, p, K], ...])");
  if (table) {
    if (gamma != 0.0) {
      const Tabulated ice = Tabulated::ice(rho0);
      return Tabulated(rho0, ice.rows(), gamma);
    }
    return Tabulated::ice(rho0);
  }
  const std::string form = "must be an array of rows [eps_v, p, K] (eps_v = ln(V/V0) <= 0, p and K in Pa)";
  auto arr = rows->as_array();
  if (!arr) r.fail_value("rows", form);
  std::vector<TableRow> out;
  auto number = [&](const toml::node& n, Dimension dim) {
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    if (auto f = n.as_floating_point()) return f->get();
    if (auto s = n.as_string()) {
      try {
        return schema::parse_quantity_as(s->get(), dim);
      } catch (const schema::UnitError& e) {
        r.fail_value("rows", e.what());
      }
    }
    r.fail_value("rows", form);
  };
  for (const auto& row : *arr) {
    auto cells = row.as_array();
    if (!cells || cells->size() != 3) r.fail_value("rows", form);
    out.push_back({number(*cells->get(0), D::dimensionless), number(*cells->get(1), D::pressure),
                   number(*cells->get(2), D::pressure)});
    for (double v : {out.back().eps_v, out.back().p, out.back().K})
      if (!std::isfinite(v)) r.fail_value("rows", "values must be finite");
  }
  try {
    return Tabulated(rho0, std::move(out), gamma);
  } catch (const std::invalid_argument& e) {
    r.fail_value("rows", e.what());
  }
}

}  // namespace

Eos read_eos(const toml::table& t, const schema::SceneSource& src, const std::string& path, const std::string& what,
             double rho0) {
  const ParameterReader type_reader(t, eos_type_schema(), src, path, what);
  if (!t.contains("type"))
    type_reader.fail_table("missing key 'type' in " + what +
                           " (one of \"gruneisen\", \"tabulated\", \"polynomial\", \"ideal_gas\")");
  const std::string type = type_reader.string("type");
  ParameterReader r(t, eos_schema(type), src, path, what + " with type \"" + type + "\"");
  r.check_keys();
  if (type == "gruneisen") {
    MieGruneisen g{rho0, r.real("C")};
    g.S1 = r.real("S1");
    g.S2 = r.real("S2");
    g.S3 = r.real("S3");
    g.gamma0 = r.real("gamma0");
    g.a = r.real("a");
    return g;
  }
  if (type == "tabulated") return read_tabulated(r, rho0);
  if (type == "polynomial") {
    Polynomial p{rho0};
    p.C0 = r.real("C0");
    p.C1 = r.real("C1");
    p.C2 = r.real("C2");
    p.C3 = r.real("C3");
    p.C4 = r.real("C4");
    p.C5 = r.real("C5");
    p.C6 = r.real("C6");
    return p;
  }
  return Polynomial::ideal_gas(rho0, r.real("gamma"));  // ideal_gas
}

}  // namespace foisph::eos
