#!/usr/bin/env python3
"""sweep_turns.py on shapes whose runs can be counted by hand."""

import unittest

from sweep_turns import between_starts, figures, strips, sweep_estimate


def rectangle(rows, cols, row0=0, col0=0):
    return [(row0 + r, col0 + c) for r in range(rows) for c in range(cols)]


class SweepEstimate(unittest.TestCase):
    def test_a_rectangle_is_swept_along_its_long_side(self):
        # 3 rows of 8, or 8 columns of 3: the rows win, 2 turns a row join.
        self.assertEqual(sweep_estimate(rectangle(3, 8)), 4)
        self.assertEqual(sweep_estimate(rectangle(8, 3)), 4)

    def test_one_cell_and_a_corridor_need_no_turn(self):
        self.assertEqual(sweep_estimate([(5, 5)]), 0)
        self.assertEqual(sweep_estimate(rectangle(1, 9)), 0)

    def test_a_staircase_border_costs_runs_both_ways(self):
        # Rows of 4, 3, 2, 1 cells, left-aligned: 4 row runs, 4 column runs.
        stairs = [(r, c) for r in range(4) for c in range(4 - r)]
        self.assertEqual(sweep_estimate(stairs), 6)

    def test_an_obstacle_inside_splits_the_runs_it_crosses(self):
        # A 4x4 block with its middle 2x2 taken out: 6 column runs, 6 row runs.
        ring = [cell for cell in rectangle(4, 4) if cell not in {(1, 1), (1, 2), (2, 1), (2, 2)}]
        self.assertEqual(sweep_estimate(ring), 10)

    def test_figures_sum_over_the_robots(self):
        response = {
            "metrics": {"free_cells": 30},
            "robots": [
                {"turns": 5, "path": [list(cell) for cell in rectangle(3, 8)]},
                {"turns": 1, "path": [list(cell) for cell in rectangle(1, 6, row0=3)]},
            ],
        }
        self.assertEqual(figures(response), (30, 6, 4))


class Strips(unittest.TestCase):
    def test_an_open_map_is_cut_along_its_long_side(self):
        # 4 x 12, 2 robots: two 4 x 6 strips of columns would each spend
        # 2 * 3, two 2 x 12 strips of rows 2 * 1 each.
        self.assertEqual(strips(["." * 12] * 4, 2), (48, 4))

    def test_one_robot_sweeps_the_whole_map(self):
        self.assertEqual(strips(["....", "....", "...."], 1), (12, 4))

    def test_obstacles_count_where_they_split_runs(self):
        # Every column is one run (column 2 only its middle cell); the wall
        # splits rows 0 and 2 in two: 5 runs either way.
        rows = ["..#..", ".....", "..#.."]
        self.assertEqual(strips(rows, 1), (13, 8))


class BetweenStarts(unittest.TestCase):
    def test_two_starts_get_a_half_each(self):
        # 4 x 8, starts at opposite corners: cutting between rows 1 and 2
        # (found before the cut between columns 3 and 4, as even) leaves
        # two 2 x 8 strips, one join each.
        self.assertEqual(between_starts(["." * 8] * 4, [[0, 1], [3, 6]]), (32, 4, [16, 16]))

    def test_starts_in_one_row_are_cut_apart_by_columns(self):
        # 8 x 4, starts in row 3: only a cut between columns keeps them
        # apart, which leaves two 8 x 2 strips, one join each.
        self.assertEqual(between_starts(["...."] * 8, [[3, 0], [3, 3]]), (32, 4, [16, 16]))

    def test_the_starts_may_allow_no_even_split(self):
        # Both starts in the first column: the cut must fall between rows
        # 0 and 1 or later, and the rows are 1 and 3 long.
        self.assertEqual(between_starts([".", ".", "."], [[0, 0], [1, 0]])[2], [1, 2])


if __name__ == "__main__":
    unittest.main()
