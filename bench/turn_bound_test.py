#!/usr/bin/env python3
"""turn_bound.py on maps whose fewest covering runs can be counted by hand."""

import unittest

from turn_bound import bound


def request(rows, robots=1):
    return {"map": {"cells": rows}, "robots": [{"id": f"r{k}"} for k in range(robots)]}


class TurnBound(unittest.TestCase):
    def test_one_cell_needs_no_turn(self):
        self.assertEqual(bound(request(["."])), (1, 1, 1, 0))

    def test_an_open_square_needs_a_run_a_row(self):
        # 3 row runs or 3 column runs cover it; no mix of fewer does.
        self.assertEqual(bound(request(["...", "...", "..."])), (9, 1, 3, 2))

    def test_a_corridor_is_one_run(self):
        self.assertEqual(bound(request(["....#", "#####"])), (4, 1, 1, 0))

    def test_an_l_is_two_runs_and_one_turn(self):
        self.assertEqual(bound(request(["#.", "#.", ".."])), (4, 1, 2, 1))

    def test_a_plus_is_two_runs(self):
        self.assertEqual(bound(request(["#.#", "...", "#.#"])), (5, 1, 2, 1))

    def test_a_comb_mixes_rows_and_columns(self):
        # The spine is one row run, each tooth below it one column run.
        self.assertEqual(bound(request(["#####", ".....", ".#.#.", ".#.#."])), (11, 1, 4, 3))

    def test_each_robot_saves_a_turn_but_never_below_zero(self):
        self.assertEqual(bound(request(["...", "...", "..."], robots=2))[3], 1)
        self.assertEqual(bound(request(["."], robots=3))[3], 0)


if __name__ == "__main__":
    unittest.main()
