#!/usr/bin/env python3
"""The ROS 2 package `vmsim` (docs/ros2/vmsim/), generated so that it cannot drift from its sources:

- msg/*.msg, package.xml, CMakeLists.txt: the `vmsim::msg::dds_` structs of runtime/dds/idl/vmsim_types.idl
  as ROS 2 messages (rmw_cyclonedds maps the message vmsim/msg/T to the DDS type vmsim::msg::dds_::T_,
  so the package is named `vmsim`);
- urdf/vmsim.urdf: the truck and arm, joints and dimensions from the model's parameter files
  (codegen_in/vehicle/truck_12t.yaml, codegen_in/plant/arm_road_maintenance.yaml), frames and joint
  names as vmsim publishes them on rt/tf and rt/joint_states (runtime/model/arm_kinematics.h);
- config/cyclonedds-loopback.xml: the Cyclone DDS configuration a scenario's `loopback: true` applies,
  as `vmsim-dds config --loopback` prints it (runtime/dds/domain.cpp, domain_xml());
- runtime/dds/ros2msg_schemas.h: every IDL struct's ROS 2 message definition with its dependencies,
  in the `ros2msg` schema encoding of MCAP recordings (what `ros2 bag` writes), for the recorder.

    ros2_files.py update --tool build/release/runtime/dds/vmsim-dds   # rewrite the files
    ros2_files.py check  --tool build/release/runtime/dds/vmsim-dds   # exit 1 when one differs

Runs under /usr/bin/python3 with python3-yaml (the generator's parameter loader).
"""

import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "codegen_in"))

from vmsimgen import params as vparams  # noqa: E402

IDL_DIR = "runtime/dds/idl"
IDL = IDL_DIR + "/vmsim_types.idl"
ROS_IDL = IDL_DIR + "/ros_types.idl"
PACKAGE = "vmsim"  # the IDL's module: vmsim::msg::dds_
OUT = "docs/ros2/" + PACKAGE
PARAM_FILES = ["codegen_in/vehicle/truck_12t.yaml", "codegen_in/plant/arm_road_maintenance.yaml"]
SCRIPT = "runtime/dds/ros2_files.py"
SCHEMAS = "runtime/dds/ros2msg_schemas.h"

# IDL primitive types -> ROS 2 .msg types (the ones rosidl maps back to the same IDL types).
PRIMITIVES = {
    "boolean": "bool", "octet": "byte", "char": "char", "float": "float32", "double": "float64",
    "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16", "int32": "int32",
    "uint32": "uint32", "int64": "int64", "uint64": "uint64", "string": "string",
    "short": "int16", "unsigned short": "uint16", "long": "int32", "unsigned long": "uint32",
    "long long": "int64", "unsigned long long": "uint64",
}
ROS_FIELD = re.compile(r"^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$")  # rosidl's rule for field names
ROS_TYPE = re.compile(r"^[A-Z][A-Za-z0-9]*$")


class IdlError(Exception):
    pass


class Field:
    def __init__(self, type_, name, array, sequence, comment):
        self.type, self.name, self.array, self.sequence, self.comment = type_, name, array, sequence, comment


class Struct:
    def __init__(self, scope, name, doc, line):
        self.scope, self.name, self.doc, self.line, self.fields = scope, name, doc, line, []

    @property
    def full(self):
        return "::".join(self.scope + [self.name])


_FIELD = re.compile(r"^(sequence<\s*(?P<seq>[\w:]+(?: [\w:]+)*)\s*>|(?P<type>[\w:]+(?: [\w:]+)*?))\s+"
                    r"(?P<name>\w+)\s*(?:\[(?P<n>\d+)\])?\s*;\s*(?://\s?(?P<c>.*))?$")


def parse_idl(path):
    """The structs of an IDL file of the subset vmsim uses: modules, structs, fields (primitive,
    scoped, sequence<T>, fixed arrays), `//` comments after a field, `///` comments before a struct.
    Anything else is an error naming the file and line."""
    scope, structs, doc, current = [], [], [], None
    rel = os.path.relpath(path, ROOT)
    for i, raw in enumerate(open(path, encoding="utf-8"), 1):
        line = raw.strip()
        where = f"{rel}:{i}"
        if current is not None:
            if line == "};":
                structs.append(current)
                current = None
            elif line and not line.startswith("//"):
                m = _FIELD.match(line)
                if not m:
                    raise IdlError(f"{where}: not a field this generator knows: {line!r}")
                current.fields.append(Field(m.group("seq") or m.group("type"), m.group("name"),
                                            int(m.group("n")) if m.group("n") else None,
                                            m.group("seq") is not None, (m.group("c") or "").strip()))
            continue
        if line.startswith("///"):
            doc.append(line[3:].strip())
        elif line.startswith("//"):
            pass
        elif not line or line.startswith("#include"):
            doc = []
        elif line.startswith("module "):
            names = re.findall(r"module\s+(\w+)\s*\{", line)
            if not names or re.sub(r"module\s+\w+\s*\{", "", line).strip():
                raise IdlError(f"{where}: cannot read {line!r}")
            scope += names
        elif re.fullmatch(r"(\}\s*;\s*)+", line):
            n = line.count("}")
            if n > len(scope):
                raise IdlError(f"{where}: '}}' without a module")
            del scope[len(scope) - n:]
        else:
            m = re.fullmatch(r"struct\s+(\w+)\s*\{", line)
            if not m:
                raise IdlError(f"{where}: not a module, struct or comment this generator knows: {line!r}")
            current = Struct(list(scope), m.group(1), doc, i)
            doc = []
    if current is not None or scope:
        raise IdlError(f"{rel}: unterminated struct or module")
    return structs


def ros_type(field, struct, known):
    """The .msg type of an IDL field (and the package it comes from, None for primitives)."""
    t, pkg = field.type, None
    if t in PRIMITIVES:
        base = PRIMITIVES[t]
    else:
        parts = t.split("::")
        if len(parts) == 1:  # a struct of the same module
            parts = struct.scope + parts
        full = "::".join(parts)
        if len(parts) != 4 or parts[1:3] != ["msg", "dds_"] or not parts[3].endswith("_") or full not in known:
            raise IdlError(f"{IDL}:{struct.line}: {struct.name}.{field.name}: type {t} is not a "
                           "<pkg>::msg::dds_::<Type>_ struct of the IDL")
        pkg, name = parts[0], parts[3][:-1]
        base = name if pkg == PACKAGE else f"{pkg}/{name}"
        pkg = None if pkg == PACKAGE else pkg
    if field.sequence:
        base += "[]"
    elif field.array is not None:
        base += f"[{field.array}]"
    return base, pkg


def messages():
    """{file name: text} of msg/*.msg, and the packages they depend on."""
    ours = parse_idl(os.path.join(ROOT, IDL))
    theirs = parse_idl(os.path.join(ROOT, ROS_IDL))
    known = {s.full for s in ours + theirs}
    files, deps = {}, set()
    for s in ours:
        if s.scope != [PACKAGE, "msg", "dds_"]:
            raise IdlError(f"{IDL}:{s.line}: struct {s.full} outside {PACKAGE}::msg::dds_")
        if not s.name.endswith("_") or not ROS_TYPE.match(s.name[:-1]):
            raise IdlError(f"{IDL}:{s.line}: struct {s.name}: a ROS 2 type is CamelCase with the trailing '_' "
                           "of rmw_cyclonedds")
        lines = [f"# Generated by {SCRIPT} from {IDL} ({s.full}); do not edit.", "#"]
        lines += [f"# {d}".rstrip() for d in s.doc] or [f"# {s.name[:-1]}"]
        lines.append("")
        for f in s.fields:
            if not ROS_FIELD.match(f.name):
                raise IdlError(f"{IDL}:{s.line}: {s.name}.{f.name}: not a ROS 2 field name (lower case, "
                               "digits, single underscores)")
            t, pkg = ros_type(f, s, known)
            if pkg:
                deps.add(pkg)
            lines.append(f"{t} {f.name}" + (f"  # {f.comment}" if f.comment else ""))
        files[f"msg/{s.name[:-1]}.msg"] = "\n".join(lines) + "\n"
    return files, sorted(deps)


def project_version():
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    m = re.search(r"project\(vmsim\s+VERSION\s+([0-9.]+)", text)
    if not m:
        raise IdlError("CMakeLists.txt: no project(vmsim VERSION x.y.z)")
    return m.group(1)


def package_xml(deps):
    d = "\n".join(f"  <depend>{p}</depend>" for p in deps)
    return f"""<?xml version="1.0"?>
<!-- Generated by {SCRIPT}; do not edit. -->
<package format="3">
  <name>{PACKAGE}</name>
  <version>{project_version()}</version>
  <description>vmsim's ROS 2 interface: the messages of its rt/vmsim/* topics ({IDL}), the URDF of
    the truck and arm, and the Cyclone DDS configuration of a run with `loopback: true`.</description>
  <maintainer email="vmsim@example.org">vmsim developers</maintainer>
  <license>the license of the vmsim repository</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
{d}
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
"""


def cmakelists(msgs, deps):
    files = "\n".join(f"  \"{m}\"" for m in sorted(msgs))
    finds = "\n".join(f"find_package({p} REQUIRED)" for p in deps)
    return f"""# Generated by {SCRIPT}; do not edit. Build in a colcon workspace (docs/ros2.md).
cmake_minimum_required(VERSION 3.8)
project({PACKAGE})

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
{finds}

rosidl_generate_interfaces(${{PROJECT_NAME}}
{files}
  DEPENDENCIES {" ".join(deps)})

install(DIRECTORY urdf config DESTINATION share/${{PROJECT_NAME}})

ament_export_dependencies(rosidl_default_runtime)
ament_package()
"""


# ---- URDF

def num(v):
    t = f"{v:.12g}"
    return "0" if t == "-0" else t


def vec(*v):
    return " ".join(num(x) for x in v)


def load_params():
    out = {}
    for f in PARAM_FILES:
        for p in vparams.load(os.path.join(ROOT, f))[1]:
            out[p.name] = p.value
    return out


def urdf():
    """The truck and arm. Joints: exactly the tf chain vmsim publishes (arm_frames() in
    runtime/model/arm_kinematics.cpp): names as in rt/joint_states, frames as in rt/tf. Visual
    shapes are drawn from the dimensions; sizes no parameter gives are marked [A]."""
    p = load_params()
    need = ["slew_bearing_x_m", "slew_bearing_y_m", "slew_bearing_z_m", "boom_pivot_radius_m", "boom_pivot_height_m",
            "boom_length_m", "arm_length_m", "tool_length_m", "wheelbase_m", "cog_to_front_axle_m", "cog_height_m",
            "track_front_m", "track_rear_m", "tire_radius_m"] + [f"{j}_{e}_rad" for j in ("slew", "boom", "arm", "tool")
                                                              for e in ("min", "max")]
    missing = [n for n in need if n not in p]
    if missing:
        raise IdlError(f"{', '.join(PARAM_FILES)}: no parameter {', '.join(missing)}")
    x_front = p["cog_to_front_axle_m"]
    x_rear = x_front - p["wheelbase_m"]
    z_wheel = p["tire_radius_m"] - p["cog_height_m"]  # wheel centres at the unloaded tire radius
    r = p["tire_radius_m"]
    # [A] visual only: frame rails from 1.2 m behind the rear axle to 1.4 m ahead of the front axle,
    # 0.3 m deep with their top at the slew bearing; the cab over the front axle; tires 0.4 m wide.
    rail_back, rail_front, rail_depth, tire_width = x_rear - 1.2, x_front + 1.4, 0.3, 0.4
    rail_top = p["slew_bearing_z_m"]
    width = min(p["track_front_m"], p["track_rear_m"]) - tire_width
    wheels = ""
    for x, track in ((x_front, p["track_front_m"]), (x_rear, p["track_rear_m"])):
        for side in (1, -1):
            wheels += f"""
    <visual>
      <origin xyz="{vec(x, side * track / 2, z_wheel)}" rpy="{vec(1.5707963267949, 0, 0)}"/>
      <geometry><cylinder radius="{num(r)}" length="{num(tire_width)}"/></geometry>
      <material name="tire"/>
    </visual>"""
    cab_len, cab_h = 1.6, 1.8  # [A] visual only

    def joint(name, parent, child, origin, axis, limits=True):
        kind = "revolute" if limits else "fixed"
        lim = (f"""
    <axis xyz="{vec(*axis)}"/>
    <limit lower="{num(p[name + '_min_rad'])}" upper="{num(p[name + '_max_rad'])}" effort="0" velocity="0"/>"""
               if limits else "")
        return f"""
  <joint name="{name}" type="{kind}">
    <parent link="{parent}"/>
    <child link="{child}"/>
    <origin xyz="{vec(*origin)}" rpy="0 0 0"/>{lim}
  </joint>"""

    def segment(name, length, size, material):
        return f"""
  <link name="{name}">
    <visual>
      <origin xyz="{vec(length / 2, 0, 0)}" rpy="0 0 0"/>
      <geometry><box size="{vec(length, size, size)}"/></geometry>
      <material name="{material}"/>
    </visual>
  </link>"""

    h, rad = p["boom_pivot_height_m"], p["boom_pivot_radius_m"]
    return f"""<?xml version="1.0"?>
<!-- Generated by {SCRIPT} from {", ".join(PARAM_FILES)}; do not edit.
     The frames and joints are the ones vmsim publishes: rt/tf (odom -> base_link -> slew_link ->
     boom_link -> arm_link -> tool_link -> tool_tip) and rt/joint_states (slew, boom, arm, tool).
     base_link is the chassis centre of gravity (x forward, y left, z up); boom, arm and tool turn
     about -y (positive = up). Wheels are drawn at rest (no steering or suspension travel: vmsim does
     not publish them as joints); visual sizes no parameter gives are assumptions [A]. Joint effort
     and velocity limits are 0: the hydraulics limit them, not a URDF value. -->
<robot name="vmsim">
  <material name="chassis"><color rgba="0.2 0.3 0.6 1"/></material>
  <material name="tire"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="arm"><color rgba="0.95 0.6 0.1 1"/></material>
  <material name="tool"><color rgba="0.5 0.5 0.5 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="{vec((rail_back + rail_front) / 2, 0, rail_top - rail_depth / 2)}" rpy="0 0 0"/>
      <geometry><box size="{vec(rail_front - rail_back, width, rail_depth)}"/></geometry>
      <material name="chassis"/>
    </visual>
    <visual>
      <origin xyz="{vec(rail_front - cab_len / 2, 0, rail_top + cab_h / 2)}" rpy="0 0 0"/>
      <geometry><box size="{vec(cab_len, width, cab_h)}"/></geometry>
      <material name="chassis"/>
    </visual>{wheels}
  </link>
{joint("slew", "base_link", "slew_link", (p["slew_bearing_x_m"], p["slew_bearing_y_m"], p["slew_bearing_z_m"]), (0, 0, 1))}
  <link name="slew_link">
    <visual>
      <origin xyz="{vec(0, 0, h / 2)}" rpy="0 0 0"/>
      <geometry><cylinder radius="0.4" length="{num(abs(h))}"/></geometry>
      <material name="arm"/>
    </visual>
    <visual>
      <origin xyz="{vec(rad / 2, 0, h)}" rpy="0 0 0"/>
      <geometry><box size="{vec(max(rad, 0.1), 0.4, 0.3)}"/></geometry>
      <material name="arm"/>
    </visual>
  </link>
{joint("boom", "slew_link", "boom_link", (rad, 0, h), (0, -1, 0))}{segment("boom_link", p["boom_length_m"], 0.3, "arm")}
{joint("arm", "boom_link", "arm_link", (p["boom_length_m"], 0, 0), (0, -1, 0))}{segment("arm_link", p["arm_length_m"], 0.22, "arm")}
{joint("tool", "arm_link", "tool_link", (p["arm_length_m"], 0, 0), (0, -1, 0))}{segment("tool_link", p["tool_length_m"], 0.15, "tool")}
{joint("tool_tip_joint", "tool_link", "tool_tip", (p["tool_length_m"], 0, 0), None, limits=False)}
  <link name="tool_tip"/>
</robot>
"""


# ---- ros2msg schemas (MCAP)

def ros2msg_schemas():
    """A C++ header: for every struct of both IDL files, its name as ROS 2 writes it
    ("sensor_msgs/msg/JointState") and its definition in MCAP's `ros2msg` encoding: the fields,
    then each struct it uses (depth first, each once) after a line of 80 '=' and `MSG: pkg/Type`."""
    ours = parse_idl(os.path.join(ROOT, IDL))
    theirs = parse_idl(os.path.join(ROOT, ROS_IDL))
    structs = {s.full: s for s in theirs + ours}

    def resolve(field, struct):
        if field.type in PRIMITIVES:
            return None
        parts = field.type.split("::")
        if len(parts) == 1:
            parts = struct.scope + parts
        full = "::".join(parts)
        if full not in structs:
            raise IdlError(f"{struct.full}.{field.name}: unknown type {field.type}")
        return structs[full]

    def ros_name(s):  # pkg/Type, as the MSG: lines and field types name it
        return f"{s.scope[0]}/{s.name[:-1]}"

    def fields(s):
        out = []
        for f in s.fields:
            dep = resolve(f, s)
            t = PRIMITIVES[f.type] if dep is None else ros_name(dep)
            if f.sequence:
                t += "[]"
            elif f.array is not None:
                t += f"[{f.array}]"
            out.append(f"{t} {f.name}")
        return out

    def text(s):
        lines, seen = fields(s), set()

        def visit(x):
            for f in x.fields:
                dep = resolve(f, x)
                if dep is not None and dep.full not in seen:
                    seen.add(dep.full)
                    lines.extend(["=" * 80, f"MSG: {ros_name(dep)}"] + fields(dep))
                    visit(dep)
        visit(s)
        return "\n".join(lines) + "\n"

    entries = []
    for s in theirs + ours:
        name = f"{s.scope[0]}/msg/{s.name[:-1]}"
        entries.append(f'    {{"{s.full}", "{name}",\n     R"ros2msg({text(s)})ros2msg"}},')
    return f"""// Generated by {SCRIPT} from {ROS_IDL} and
// {IDL}; do not edit.
#pragma once

#include <array>
#include <string_view>

namespace vmsim::dds {{

/// An IDL struct as a ROS 2 message: its DDS type name, its ROS 2 name and its definition in
/// MCAP's `ros2msg` schema encoding (the fields, then each type it uses after a line of 80 '=').
struct Ros2Schema {{
  std::string_view dds_type;  ///< "sensor_msgs::msg::dds_::JointState_"
  std::string_view name;      ///< "sensor_msgs/msg/JointState"
  std::string_view text;
}};

inline constexpr std::array<Ros2Schema, {len(entries)}> kRos2Schemas{{{{
""" + "\n".join(entries) + """
}};

}  // namespace vmsim::dds
"""


# ---- Cyclone DDS

def cyclone_xml(tool):
    r = subprocess.run([tool, "config", "--loopback"], capture_output=True, text=True, check=False)
    if r.returncode != 0 or not r.stdout.startswith("<CycloneDDS"):
        raise IdlError(f"{tool} config --loopback failed (rc {r.returncode}): {r.stderr.strip()}")
    return (f"<!-- Generated by {SCRIPT} from `vmsim-dds config --loopback` (what a scenario's\n"
            "     `loopback: true` and `--loopback` configure); do not edit. For ROS 2 nodes on the same\n"
            "     machine as such a run: CYCLONEDDS_URI=file://$PWD/cyclonedds-loopback.xml (docs/ros2.md). -->\n"
            + r.stdout)


def expected(tool):
    msgs, deps = messages()
    files = dict(msgs)
    files["package.xml"] = package_xml(deps)
    files["CMakeLists.txt"] = cmakelists(msgs, deps)
    files["urdf/vmsim.urdf"] = urdf()
    files["config/cyclonedds-loopback.xml"] = cyclone_xml(tool)
    out = {f"{OUT}/{name}": text for name, text in files.items()}
    out[SCHEMAS] = ros2msg_schemas()
    return out


def on_disk():
    base = os.path.join(ROOT, OUT)
    out = set()
    for d, _, names in os.walk(base):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), ROOT))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mode", choices=["update", "check"])
    ap.add_argument("--tool", required=True, help="the vmsim-dds program (prints the Cyclone configuration)")
    a = ap.parse_args()
    try:
        files = expected(a.tool)
    except (IdlError, vparams.ParamError, OSError) as e:
        print(f"ros2_files: {e}", file=sys.stderr)
        return 2
    base = ROOT
    stale = sorted(on_disk() - set(files))
    if a.mode == "update":
        for name, text in files.items():
            path = os.path.join(base, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
            if old != text:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
                print(f"wrote {name}")
        for name in stale:
            os.remove(os.path.join(base, name))
            print(f"removed {name}")
        return 0
    bad = []
    for name, text in sorted(files.items()):
        path = os.path.join(base, name)
        if not os.path.exists(path):
            bad.append(f"{name}: missing")
        elif open(path, encoding="utf-8").read() != text:
            bad.append(f"{name}: differs from what its sources give")
    bad += [f"{name}: not generated (stale)" for name in stale]
    if bad:
        print("FAIL: the ROS 2 package or the ros2msg schemas drifted from the IDL, the parameters or the DDS configuration:\n  "
              + "\n  ".join(bad) + "\nrun: cmake --build <build dir> --target update_ros2_files", file=sys.stderr)
        return 1
    print(f"ok: {len(files)} files ({OUT}/, {SCHEMAS}) match {IDL}, {', '.join(PARAM_FILES)} and `vmsim-dds config --loopback`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
