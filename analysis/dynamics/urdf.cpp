#include "analysis/dynamics/urdf.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "analysis/mass/bodies.hpp"

namespace blue::dynamics {

namespace {

// ---- writing ---------------------------------------------------------------------------

std::string num(double v) {
  if (v == 0.0) return "0";  // also turns -0 into 0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

// Fixed-axis roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (URDF <origin rpy>).
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  if (cp > 1e-12) {
    return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), cp), std::atan2(R(1, 0), R(0, 0)));
  }
  // Gimbal lock (pitch = ±90 deg): choose yaw = 0.
  if (R(2, 0) < 0) return Eigen::Vector3d(std::atan2(R(0, 1), R(1, 1)), M_PI / 2, 0.0);
  return Eigen::Vector3d(std::atan2(-R(0, 1), R(1, 1)), -M_PI / 2, 0.0);
}

Eigen::Matrix3d rot_of(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string origin(const Eigen::Isometry3d& X) {
  return "<origin xyz=\"" + vec(X.translation()) + "\" rpy=\"" + vec(rpy_of(X.linear())) + "\"/>";
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// ---- a small XML reader ---------------------------------------------------------------

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attr;
  std::vector<std::unique_ptr<XmlNode>> children;
  int line = 0;
  std::vector<const XmlNode*> all(const std::string& n) const {
    std::vector<const XmlNode*> r;
    for (const auto& c : children)
      if (c->name == n) r.push_back(c.get());
    return r;
  }
  const XmlNode* first(const std::string& n) const {
    for (const auto& c : children)
      if (c->name == n) return c.get();
    return nullptr;
  }
};

class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& source) : s_(text), src_(source) {}

  std::unique_ptr<XmlNode> parse_document() {
    skip_misc();
    if (!peek('<')) fail("expected the root element");
    auto root = element();
    skip_misc();
    if (i_ < s_.size()) fail("text after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream m;
    m << src_ << ":" << line() << ": malformed XML: " << what;
    throw InputError(m.str());
  }
  int line() const {
    int l = 1;
    for (std::size_t k = 0; k < i_ && k < s_.size(); ++k) l += s_[k] == '\n';
    return l;
  }
  bool peek(char c) const { return i_ < s_.size() && s_[i_] == c; }
  bool starts(const char* t) const { return s_.compare(i_, std::char_traits<char>::length(t), t) == 0; }
  void ws() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_until(const char* end) {
    const std::size_t k = s_.find(end, i_);
    if (k == std::string::npos) fail(std::string("missing '") + end + "'");
    i_ = k + std::char_traits<char>::length(end);
  }
  // Comments, processing instructions, DOCTYPE and whitespace between elements.
  void skip_misc() {
    for (;;) {
      ws();
      if (starts("<!--")) skip_until("-->");
      else if (starts("<?")) skip_until("?>");
      else if (starts("<!")) skip_until(">");
      else return;
    }
  }
  std::string name() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == ':' ||
                              s_[i_] == '-' || s_[i_] == '.'))
      ++i_;
    if (b == i_) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string unescape(const std::string& v) {
    std::string o;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] != '&') {
        o += v[k];
        continue;
      }
      const std::size_t e = v.find(';', k);
      if (e == std::string::npos) fail("unterminated entity in an attribute");
      const std::string ent = v.substr(k + 1, e - k - 1);
      if (ent == "amp") o += '&';
      else if (ent == "lt") o += '<';
      else if (ent == "gt") o += '>';
      else if (ent == "quot") o += '"';
      else if (ent == "apos") o += '\'';
      else fail("unknown entity &" + ent + ";");
      k = e;
    }
    return o;
  }
  std::unique_ptr<XmlNode> element() {
    auto n = std::make_unique<XmlNode>();
    n->line = line();
    ++i_;  // '<'
    n->name = name();
    for (;;) {
      ws();
      if (starts("/>")) {
        i_ += 2;
        return n;
      }
      if (peek('>')) {
        ++i_;
        break;
      }
      const std::string key = name();
      ws();
      if (!peek('=')) fail("expected '=' after attribute " + key);
      ++i_;
      ws();
      if (!peek('"') && !peek('\'')) fail("attribute " + key + " needs a quoted value");
      const char q = s_[i_++];
      const std::size_t e = s_.find(q, i_);
      if (e == std::string::npos) fail("unterminated value of attribute " + key);
      n->attr[key] = unescape(s_.substr(i_, e - i_));
      i_ = e + 1;
    }
    // Content: child elements, comments, text (ignored).
    for (;;) {
      if (i_ >= s_.size()) fail("element <" + n->name + "> is not closed");
      if (starts("</")) {
        i_ += 2;
        const std::string end = name();
        if (end != n->name) fail("</" + end + "> closes <" + n->name + ">");
        ws();
        if (!peek('>')) fail("expected '>'");
        ++i_;
        return n;
      }
      if (starts("<!--")) skip_until("-->");
      else if (starts("<![CDATA[")) skip_until("]]>");
      else if (starts("<?")) skip_until("?>");
      else if (peek('<')) n->children.push_back(element());
      else ++i_;
    }
  }
  const std::string& s_;
  std::string src_;
  std::size_t i_ = 0;
};

double attr_num(const XmlNode& n, const std::string& key, const std::string& src, bool required, double fallback = 0.0) {
  const auto it = n.attr.find(key);
  if (it == n.attr.end()) {
    if (!required) return fallback;
    throw InputError(src + ":" + std::to_string(n.line) + ": <" + n.name + "> needs attribute " + key);
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  while (end && *end && std::isspace(static_cast<unsigned char>(*end))) ++end;
  if (!end || *end || !std::isfinite(v))
    throw InputError(src + ":" + std::to_string(n.line) + ": <" + n.name + " " + key + "=\"" + it->second +
                     "\">: not a finite number");
  return v;
}

Eigen::Vector3d attr_vec(const XmlNode* n, const std::string& key, const std::string& src) {
  if (!n || !n->attr.count(key)) return Eigen::Vector3d::Zero();
  std::istringstream in(n->attr.at(key));
  Eigen::Vector3d v;
  if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite())
    throw InputError(src + ":" + std::to_string(n->line) + ": <" + n->name + " " + key + "=\"" + n->attr.at(key) +
                     "\">: expected three numbers");
  return v;
}

Eigen::Isometry3d attr_origin(const XmlNode* o, const std::string& src) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = attr_vec(o, "xyz", src);
  X.linear() = rot_of(attr_vec(o, "rpy", src));
  return X;
}

std::string attr_str(const XmlNode& n, const std::string& key, const std::string& src) {
  const auto it = n.attr.find(key);
  if (it == n.attr.end())
    throw InputError(src + ":" + std::to_string(n.line) + ": <" + n.name + "> needs attribute " + key);
  return it->second;
}

}  // namespace

RobotExtras robot_extras(const BuiltRobot& robot, const DynamicsSpec& spec, const mass::MassResult* mass) {
  RobotExtras e;
  for (const Actuator& a : robot.actuators) {
    e.gear_ratio.push_back(a.reduction());
    // Behind a series spring the rotor is its own state, not armature of the rigid joint.
    e.rotor_inertia.push_back(a.series_stiffness > 0 ? 0.0 : a.motor.rotor_inertia);
  }
  if (spec.robot.tree_form) {
    // A joint tree: the links merged into the base body, combined in its frame.
    std::vector<NamedInertial> by_link;
    if (mass)
      for (const mass::BodyResult& b : mass->bodies)
        by_link.push_back(NamedInertial{b.name, Inertial{b.mp.mass, b.mp.com, b.mp.inertia_com}});
    if (mass) {
      const Inertial base = combine_link_inertials(spec.robot, by_link, "bodies.links")[0];
      if (base.mass > 0) e.base_inertial = base;
    } else if (spec.robot.base_inertial) {
      e.base_inertial = spec.robot.base_inertial;
    }
    return e;
  }
  if (mass) {
    if (const mass::BodyResult* b = mass->find(spec.robot.base_body)) {
      if (b->frame != 0)
        throw InputError("bodies: body " + b->name + " is in frame " + std::to_string(b->frame) +
                         ", but it is the fixed base (robot.base_body), whose link frame is 0");
      Inertial in;
      in.mass = b->mp.mass;
      in.p_LLcm_L = b->mp.com;
      in.I_LLcm_L = b->mp.inertia_com;
      e.base_inertial = in;
    }
  }
  return e;
}

void validate(const Model& model, const RobotExtras& e) {
  const int n = model.nq();
  if (!e.gear_ratio.empty() || !e.rotor_inertia.empty()) {
    if (static_cast<int>(e.gear_ratio.size()) != n || static_cast<int>(e.rotor_inertia.size()) != n) {
      std::ostringstream s;
      s << "robot export: expected " << n << " gear ratios and rotor inertias (one per joint), got "
        << e.gear_ratio.size() << " and " << e.rotor_inertia.size();
      throw InputError(s.str());
    }
    for (int i = 0; i < n; ++i) {
      const std::string j = "joint " + model.joint_names[i];
      require(std::isfinite(e.gear_ratio[i]) && e.gear_ratio[i] > 0, j + ".gear_ratio", e.gear_ratio[i], "",
              "must be > 0");
      require(std::isfinite(e.rotor_inertia[i]) && e.rotor_inertia[i] >= 0, j + ".rotor_inertia", e.rotor_inertia[i],
              "kg*m^2", "must be >= 0");
      const double reflected = e.gear_ratio[i] * e.gear_ratio[i] * e.rotor_inertia[i];
      require(std::abs(reflected - model.armature[i]) <= 1e-12 * std::max(1e-12, model.armature[i]),
              j + ": N^2 J_m", reflected, "kg*m^2",
              "must equal the model's armature " + num(model.armature[i]) + " kg*m^2");
    }
  }
  std::vector<std::string> names = model.body_names;
  names.push_back(model.base_name);
  names.push_back(model.tool_name);
  for (const std::string& name : names)
    if (name == "world") throw InputError("robot export: no body or frame may be named 'world' (the root link's name)");
  if (e.base_inertial) {
    // The Model's own checks on a one-body copy (mass > 0, symmetric positive-definite inertia,
    // triangle inequality).
    Model one = model;
    one.body.assign(n, *e.base_inertial);
    one.body_names.assign(n, model.base_name);
    try {
      validate(one);
    } catch (const InputError& err) {
      throw InputError(std::string("robot export: base inertial: ") + err.what());
    }
  }
}

double exported_mass(const Model& model, const RobotExtras& extras) {
  double m = extras.base_inertial ? extras.base_inertial->mass : 0.0;
  for (const Inertial& b : model.body) m += b.mass;
  return m;
}

std::string to_urdf(const Model& model, const std::string& robot_name, const RobotExtras& act) {
  validate(model);
  validate(model, act);
  const int n = model.nq();
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n";
  o << "<!-- Written by blue (analysis/dynamics/urdf.cpp). Root link world: massless, the world frame W (stance "
       "foot point, z up). "
    << xml_escape(model.base_name)
    << ": the fixed stance body at DH frame {0}. Each child link frame is the modified-DH frame of its joint; "
       "inertia tensors about the COM in that frame. -->\n";
  o << "<robot name=\"" << xml_escape(robot_name) << "\" xmlns:drake=\"http://drake.mit.edu\">\n";
  o << "  <link name=\"world\"/>\n";
  o << "  <joint name=\"" << xml_escape(model.base_name) << "_fixed\" type=\"fixed\">\n"
    << "    <parent link=\"world\"/>\n"
    << "    <child link=\"" << xml_escape(model.base_name) << "\"/>\n"
    << "    " << origin(model.X_W0) << "\n"
    << "  </joint>\n";
  const auto inertial = [&o](const Inertial& b) {
    const Eigen::Matrix3d& I = b.I_LLcm_L;
    o << "    <inertial>\n"
      << "      <origin xyz=\"" << vec(b.p_LLcm_L) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass value=\"" << num(b.mass) << "\"/>\n"
      << "      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
      << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2)) << "\"/>\n"
      << "    </inertial>\n";
  };
  if (act.base_inertial) {
    o << "  <link name=\"" << xml_escape(model.base_name) << "\">\n";
    inertial(*act.base_inertial);
    o << "  </link>\n";
  } else {
    o << "  <link name=\"" << xml_escape(model.base_name) << "\"/>\n";
  }
  std::string parent = model.base_name;
  for (int i = 0; i < n; ++i) {
    o << "  <link name=\"" << xml_escape(model.body_names[i]) << "\">\n";
    inertial(model.body[i]);
    o << "  </link>\n";
    const Eigen::Isometry3d X = dh_transform(model.link[i], 0.0);
    const JointLimit& l = model.limit[i];
    o << "  <joint name=\"" << xml_escape(model.joint_names[i]) << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << xml_escape(parent) << "\"/>\n"
      << "    <child link=\"" << xml_escape(model.body_names[i]) << "\"/>\n"
      << "    " << origin(X) << "\n"
      << "    <axis xyz=\"0 0 1\"/>\n"
      << "    <limit lower=\"" << num(l.lower) << "\" upper=\"" << num(l.upper) << "\" effort=\"" << num(l.effort)
      << "\" velocity=\"" << num(l.velocity) << "\"/>\n"
      << "    <dynamics damping=\"" << num(model.damping[i]) << "\" friction=\"0\"/>\n"
      << "  </joint>\n";
    parent = model.body_names[i];
  }
  o << "  <link name=\"" << xml_escape(model.tool_name) << "\"/>\n"
    << "  <joint name=\"" << xml_escape(model.tool_name) << "_fixed\" type=\"fixed\">\n"
    << "    <parent link=\"" << xml_escape(parent) << "\"/>\n"
    << "    <child link=\"" << xml_escape(model.tool_name) << "\"/>\n"
    << "    " << origin(model.X_nT) << "\n"
    << "  </joint>\n";
  for (int i = 0; !act.gear_ratio.empty() && i < n; ++i) {
    o << "  <transmission name=\"" << xml_escape(model.joint_names[i]) << "_transmission\">\n"
      << "    <type>transmission_interface/SimpleTransmission</type>\n"
      << "    <joint name=\"" << xml_escape(model.joint_names[i]) << "\">\n"
      << "      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>\n"
      << "    </joint>\n"
      << "    <actuator name=\"" << xml_escape(model.joint_names[i]) << "_motor\">\n"
      << "      <mechanicalReduction>" << num(act.gear_ratio[i]) << "</mechanicalReduction>\n"
      << "      <drake:gear_ratio value=\"" << num(act.gear_ratio[i]) << "\"/>\n"
      << "      <drake:rotor_inertia value=\"" << num(act.rotor_inertia[i]) << "\"/>\n"
      << "    </actuator>\n"
      << "  </transmission>\n";
  }
  o << "</robot>\n";
  return o.str();
}

void write_urdf(const std::string& path, const Model& model, const std::string& robot_name, const RobotExtras& act) {
  write_text_atomically(path, to_urdf(model, robot_name, act));
}

Model read_urdf(const std::string& text, const std::string& src, const std::vector<std::string>& expected, double g) {
  XmlReader reader(text, src);
  const std::unique_ptr<XmlNode> root = reader.parse_document();
  if (root->name != "robot") throw InputError(src + ": the root element is <" + root->name + ">, expected <robot>");
  std::map<std::string, const XmlNode*> links;
  for (const XmlNode* l : root->all("link")) links[attr_str(*l, "name", src)] = l;
  // Joints by parent link; the root is the link that is nobody's child.
  std::map<std::string, const XmlNode*> by_parent;
  std::map<std::string, bool> is_child;
  for (const XmlNode* j : root->all("joint")) {
    const XmlNode* p = j->first("parent");
    const XmlNode* c = j->first("child");
    if (!p || !c) throw InputError(src + ":" + std::to_string(j->line) + ": <joint> needs <parent> and <child>");
    const std::string pl = attr_str(*p, "link", src), cl = attr_str(*c, "link", src);
    if (!links.count(pl) || !links.count(cl))
      throw InputError(src + ":" + std::to_string(j->line) + ": joint " + attr_str(*j, "name", src) +
                       " names a link that is not defined");
    if (by_parent.count(pl))
      throw InputError(src + ":" + std::to_string(j->line) + ": link " + pl +
                       " has two child joints; only a serial chain can be read");
    by_parent[pl] = j;
    is_child[cl] = true;
  }
  std::string base;
  for (const auto& [name, l] : links)
    if (!is_child.count(name)) {
      if (!base.empty()) throw InputError(src + ": more than one root link (" + base + ", " + name + ")");
      base = name;
    }
  if (base.empty()) throw InputError(src + ": no root link (the joints form a loop)");
  Model m;
  m.base_name = base;
  m.gravity_W = Eigen::Vector3d(0, 0, -g);
  std::map<std::string, std::pair<double, double>> rotor;  // joint -> (gear ratio, rotor inertia)
  for (const XmlNode* t : root->all("transmission")) {
    const XmlNode* jn = t->first("joint");
    const XmlNode* an = t->first("actuator");
    if (!jn || !an) continue;
    const XmlNode* gr = an->first("drake:gear_ratio");
    const XmlNode* ri = an->first("drake:rotor_inertia");
    if (gr && ri) rotor[attr_str(*jn, "name", src)] = {attr_num(*gr, "value", src, true), attr_num(*ri, "value", src, true)};
  }
  std::vector<double> damping, armature;
  Eigen::Isometry3d X_prev_fixed = Eigen::Isometry3d::Identity();  // fixed joints before the first revolute
  std::string link = base;
  bool seen_revolute = false;
  while (by_parent.count(link)) {
    const XmlNode* j = by_parent[link];
    const std::string jname = attr_str(*j, "name", src);
    const std::string type = attr_str(*j, "type", src);
    const Eigen::Isometry3d X = attr_origin(j->first("origin"), src);
    const std::string child = attr_str(*j->first("child"), "link", src);
    const std::string where = src + ":" + std::to_string(j->line) + ": joint " + jname;
    if (type == "fixed") {
      if (by_parent.count(child)) {
        if (seen_revolute) throw InputError(where + ": a fixed joint inside the chain is not supported");
        X_prev_fixed = X_prev_fixed * X;
      } else {
        m.tool_name = child;
        m.X_nT = X;
      }
      link = child;
      continue;
    }
    if (type != "revolute" && type != "continuous")
      throw InputError(where + ": type '" + type + "' is not supported (revolute, continuous or fixed)");
    const Eigen::Vector3d axis = attr_vec(j->first("axis"), "xyz", src);
    if ((axis - Eigen::Vector3d::UnitZ()).norm() > 1e-12)
      throw InputError(where + ": axis must be \"0 0 1\" (the joint's DH z axis)");
    DhLink dh;
    if (!seen_revolute) {
      m.base_name = link;         // the link the first revolute joint hangs from
      m.X_W0 = X_prev_fixed * X;  // frame {0} = frame {1} at q = 0
      dh = DhLink{0.0, 0.0, 0.0, 0.0};
    } else {
      // Decompose X = RotX(α) TransX(a) RotZ(θ) TransZ(d).
      const Eigen::Matrix3d& R = X.linear();
      const Eigen::Vector3d& p = X.translation();
      dh.alpha = std::atan2(-R(1, 2), R(2, 2));
      dh.theta_offset = std::atan2(-R(0, 1), R(0, 0));
      dh.a = p.x();
      dh.d = -std::sin(dh.alpha) * p.y() + std::cos(dh.alpha) * p.z();
      // An origin that is no modified-DH transform is kept as the joint's placement.
      if ((dh_transform(dh, 0.0).matrix() - X.matrix()).cwiseAbs().maxCoeff() > 1e-9) dh = placed_link(X);
    }
    seen_revolute = true;
    m.link.push_back(dh);
    m.joint_names.push_back(jname);
    m.body_names.push_back(child);
    const XmlNode* lim = j->first("limit");
    JointLimit L;
    if (type == "continuous" || !lim) {
      L = JointLimit{-M_PI, M_PI, 1e3, 1e3};
    } else {
      L.lower = attr_num(*lim, "lower", src, false, 0.0);
      L.upper = attr_num(*lim, "upper", src, false, 0.0);
      L.effort = attr_num(*lim, "effort", src, true);
      L.velocity = attr_num(*lim, "velocity", src, true);
    }
    m.limit.push_back(L);
    const XmlNode* dyn = j->first("dynamics");
    damping.push_back(dyn ? attr_num(*dyn, "damping", src, false, 0.0) : 0.0);
    armature.push_back(rotor.count(jname) ? rotor[jname].first * rotor[jname].first * rotor[jname].second : 0.0);
    // The child's inertial, moved into the link frame.
    const XmlNode* in = links[child]->first("inertial");
    if (!in) throw InputError(src + ": link " + child + " moved by joint " + jname + " has no <inertial>");
    const Eigen::Isometry3d Xc = attr_origin(in->first("origin"), src);
    const XmlNode* mass = in->first("mass");
    const XmlNode* ii = in->first("inertia");
    if (!mass || !ii) throw InputError(src + ": link " + child + ": <inertial> needs <mass> and <inertia>");
    Inertial b;
    b.mass = attr_num(*mass, "value", src, true);
    Eigen::Matrix3d I;
    I << attr_num(*ii, "ixx", src, true), attr_num(*ii, "ixy", src, false), attr_num(*ii, "ixz", src, false),
        attr_num(*ii, "ixy", src, false), attr_num(*ii, "iyy", src, true), attr_num(*ii, "iyz", src, false),
        attr_num(*ii, "ixz", src, false), attr_num(*ii, "iyz", src, false), attr_num(*ii, "izz", src, true);
    b.p_LLcm_L = Xc.translation();
    b.I_LLcm_L = Xc.linear() * I * Xc.linear().transpose();
    m.body.push_back(b);
    link = child;
  }
  if (m.link.empty()) throw InputError(src + ": no revolute joint found in the chain from root link " + base);
  const int n = m.nq();
  m.damping = Eigen::Map<const Eigen::VectorXd>(damping.data(), n);
  m.armature = Eigen::Map<const Eigen::VectorXd>(armature.data(), n);
  if (!expected.empty() && expected != m.joint_names) {
    std::ostringstream s;
    s << src << ": joint order mismatch: the chain from " << base << " has";
    for (const auto& j : m.joint_names) s << ' ' << j;
    s << "; expected";
    for (const auto& j : expected) s << ' ' << j;
    throw InputError(s.str());
  }
  try {
    validate(m);
  } catch (const InputError& e) {
    throw InputError(src + ": " + e.what());
  }
  return m;
}

Model read_urdf_file(const std::string& path, const std::vector<std::string>& expected, double g) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open URDF file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return read_urdf(ss.str(), path, expected, g);
}

}  // namespace blue::dynamics
