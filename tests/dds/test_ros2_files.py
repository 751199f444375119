#!/usr/bin/env python3
"""runtime/dds/ros2_files.py refuses what it cannot turn into a valid ROS 2 message, naming the line."""

import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "runtime", "dds"))
import ros2_files  # noqa: E402

HEAD = '#include "ros_types.idl"\n\nmodule vmsim { module msg { module dds_ {\n'
TAIL = '}; }; };\n'


class Rejects(unittest.TestCase):
    def messages(self, body):
        with tempfile.NamedTemporaryFile("w", suffix=".idl", delete=False) as f:
            f.write(HEAD + body + TAIL)
        old = ros2_files.IDL
        ros2_files.IDL = f.name  # absolute: os.path.join(ROOT, it) is it
        try:
            return ros2_files.messages()
        finally:
            ros2_files.IDL = old
            os.unlink(f.name)

    def test_a_good_struct_becomes_a_msg(self):
        files, deps = self.messages("  /// doc\n  struct Good_ {\n    std_msgs::msg::dds_::Header_ header;\n"
                                    "    double x_m[3];  // [m]\n    sequence<string> names;\n  };\n")
        self.assertIn("std_msgs/Header header\nfloat64[3] x_m  # [m]\nstring[] names\n", files["msg/Good.msg"])
        self.assertEqual(deps, ["std_msgs"])

    def test_field_names_follow_rosidl(self):
        for name in ("Bad", "bad__name", "bad_", "2bad"):
            with self.assertRaisesRegex(ros2_files.IdlError, r":\d+: .*not a (ROS 2 field name|field)"):
                self.messages("  struct S_ {\n    double %s;\n  };\n" % name)

    def test_unknown_types_and_constructs_are_refused(self):
        with self.assertRaisesRegex(ros2_files.IdlError, "Nowhere_"):
            self.messages("  struct S_ {\n    foo::msg::dds_::Nowhere_ x;\n  };\n")
        with self.assertRaisesRegex(ros2_files.IdlError, r":4: .*typedef"):
            self.messages("  typedef double Real;\n")
        with self.assertRaisesRegex(ros2_files.IdlError, "trailing '_'"):
            self.messages("  struct NoUnderscore {\n    double x;\n  };\n")


if __name__ == "__main__":
    unittest.main()
