#include "contact/scene_keys.h"

namespace foisph::contact {

using schema::Range;
using D = schema::Dimension;

const schema::ParameterSchema& wall_schema() {
  static const schema::ParameterSchema s = [] {
    const WallSpec d;
    schema::ParameterSchema p("[[wall]]");
    p.required_string("name", {}, "wall name, referenced by [[contact]] master")
        .vector3("point", D::length, d.point, "a point on the plane (centre of the pressure disc)")
        .vector3("normal", D::dimensionless, d.normal, "normal towards the particles' side (normalised)")
        .real("pressure_disc_radius", D::length, d.pressure_disc_radius, Range::non_negative(),
              "radius of the centre-pressure disc around point; 0 = none");
    return p;
  }();
  return s;
}

const schema::ParameterSchema& contact_schema() {
  static const schema::ParameterSchema s = [] {
    const ContactSpec d;
    schema::ParameterSchema p("[[contact]]");
    p.required_string("slave", {}, "name of a [[body]]")
        .required_string("master", {}, "name of a [[wall]] or a [[shell]] part")
        .real("penalty_scale", D::dimensionless, d.penalty.penalty_scale, Range::open_closed(0, 1),
              "SF in k = SF m / dt^2 (docs/physics.md §7)")
        .real("offset_factor", D::dimensionless, d.offset_factor, Range::closed(0, 2),
              "contact gap = offset_factor * pitch of the slave body")
        .real("friction", D::dimensionless, d.penalty.friction, Range::non_negative(), "Coulomb coefficient")
        .real("damping", D::dimensionless, d.penalty.damping, Range::closed(0, 1),
              "fraction of critical damping of the penalty spring (stops the contact layer's rebound)");
    return p;
  }();
  return s;
}

WallSpec read_wall(const toml::table& t, const schema::SceneSource& src, const std::string& name) {
  const schema::ParameterReader r = schema::element_reader(t, wall_schema(), src, "wall", name);
  r.check_keys();
  WallSpec w;
  w.name = r.string("name");
  schema::check_name(r, "name", w.name);
  w.point = r.vector3("point");
  w.normal = schema::unit_vector(r, "normal");
  w.pressure_disc_radius = r.real("pressure_disc_radius");
  return w;
}

ContactSpec read_contact(const toml::table& t, const schema::SceneSource& src, const std::string& name) {
  const schema::ParameterReader r = schema::element_reader(t, contact_schema(), src, "contact", name);
  r.check_keys();
  ContactSpec c;
  c.slave = r.string("slave");
  c.master = r.string("master");
  c.penalty.penalty_scale = r.real("penalty_scale");
  c.offset_factor = r.real("offset_factor");
  c.penalty.friction = r.real("friction");
  c.penalty.damping = r.real("damping");
  return c;
}

}  // namespace foisph::contact
