#!/usr/bin/env python3
"""The structure check's own test (run by scripts/check.sh): each fixture under
scripts/fixtures/circles/ holds one kind of import circle that the module check must find, and
`clean/` none. Run: `python3 scripts/test_structure.py`."""

import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import structure  # noqa: E402

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "circles"


class ModuleCircles(unittest.TestCase):
    def circles(self, name):
        return structure.module_circles(FIXTURES / name / "src")

    def test_a_brace_group_with_a_bare_module_path_is_a_circle(self):
        self.assertEqual(self.circles("brace"), ["a <-> b", "module level: a <-> b"])

    def test_a_root_reexport_is_resolved_to_its_module(self):
        self.assertEqual(self.circles("root"), ["a <-> b", "module level: a <-> b"])

    def test_an_inline_root_path_is_resolved_to_its_module(self):
        self.assertEqual(self.circles("inline"), ["a <-> b", "module level: a <-> b"])
        self.assertEqual(
            [p.split(": ")[1] for p in structure.inline_root_paths(FIXTURES / "inline" / "src")],
            ["crate::Other"],
        )

    def test_parents_children_and_one_way_siblings_are_no_circle(self):
        self.assertEqual(self.circles("clean"), [])
        edges = structure.module_edges(FIXTURES / "clean" / "src")
        # The edges are seen (so "no circle" is not "saw nothing"): parent to child, sibling to
        # sibling through a brace group, and a grandchild to the root's other module.
        self.assertTrue({("outer", "outer::inner"), ("outer::inner", "outer::side"), ("outer::side", "leaf")} <= edges)


if __name__ == "__main__":
    unittest.main(verbosity=2)
