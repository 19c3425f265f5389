#!/usr/bin/env python3
"""svg_chart.py, make_large.py, make_variants.py and anytime_curve.py's series on small inputs."""

import random
import unittest
import xml.etree.ElementTree as ET

import anytime_curve
import make_large
import make_variants
import svg_chart

SVG = "{http://www.w3.org/2000/svg}"


def components(grid):
    """How many 4-connected components the free cells of grid make."""
    rows, cols = len(grid), len(grid[0])
    seen = set()
    count = 0
    for r0 in range(rows):
        for c0 in range(cols):
            if grid[r0][c0] != make_large.FREE or (r0, c0) in seen:
                continue
            count += 1
            seen.add((r0, c0))
            frontier = [(r0, c0)]
            while frontier:
                r, c = frontier.pop()
                for n in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
                    if 0 <= n[0] < rows and 0 <= n[1] < cols and grid[n[0]][n[1]] == make_large.FREE \
                            and n not in seen:
                        seen.add(n)
                        frontier.append(n)
    return count


class Ticks(unittest.TestCase):
    def test_log_axis_ends_on_1_2_5_ticks_around_the_data(self):
        start, end, ticks = svg_chart.log_ticks(0.064, 4.3)
        self.assertAlmostEqual(start, 0.05)
        self.assertAlmostEqual(end, 5)
        for expected, got in zip([0.05, 0.1, 0.2, 0.5, 1, 2, 5], ticks):
            self.assertAlmostEqual(expected, got)

    def test_linear_axis_covers_the_data_in_few_round_steps(self):
        start, end, ticks = svg_chart.linear_ticks(1.0, 1.386)
        self.assertAlmostEqual(start, 1.0)
        self.assertGreaterEqual(end, 1.386)
        self.assertLessEqual(len(ticks), 9)
        self.assertAlmostEqual(ticks[1] - ticks[0], 0.05)


class Render(unittest.TestCase):
    def test_one_polyline_a_series_and_a_diamond_a_marked_point(self):
        chart = svg_chart.Chart(title="t", x_label="x", y_label="y", caption="c", marker_label="default",
                                series=[svg_chart.Series("a", [(0.1, 1.3), (1, 1.1)], "#000", marked=[(0.5, 1.2)],
                                                         point_labels=["1k", "4k"]),
                                        svg_chart.Series("b", [(2, 1.05), (9, 1.01)], "#111", dash="7 4")])
        root = ET.fromstring(svg_chart.render(chart))
        self.assertEqual(len(root.findall(SVG + "polyline")), 2)
        self.assertEqual(len(root.findall(SVG + "polygon")), 2)  # the marked point and the legend's
        texts = [t.text for t in root.findall(SVG + "text")]
        self.assertIn("1k", texts)
        self.assertIn("b", texts)


class Series(unittest.TestCase):
    def test_the_default_run_is_a_marker_and_the_ladder_is_ordered_by_budget(self):
        row = lambda budget, cpu, ratio: {"map": "m", "threads": "", "budget": budget, "exit": 0,
                                          "cpu_s": cpu, "wall_s": cpu, "llp_lb": ratio}
        rows = [row(0, "0.5", "1.2"), row(4000, "0.9", "1.1"), row(250, "0.2", "1.4"),
                dict(row(16000, "9", ""), exit=3)]
        (series,) = anytime_curve.series_of(rows, "cpu")
        self.assertEqual(series.points, [(0.2, 1.4), (0.9, 1.1)])
        self.assertEqual(series.marked, [(0.5, 1.2)])
        self.assertEqual(series.point_labels, ["250", "4k"])


class LargeMaps(unittest.TestCase):
    def test_warehouse_racks_are_one_wide_with_aisles_of_one_or_two_and_all_cells_reachable(self):
        grid = make_large.warehouse_grid(60, 130, random.Random(3), staging_rows=5)
        rack_rows = [r for r, row in enumerate(grid) if make_large.BLOCKED in row]
        self.assertGreater(len(rack_rows), 10)
        self.assertTrue(all(b - a in (2, 3) for a, b in zip(rack_rows, rack_rows[1:])))
        self.assertEqual(components(grid), 1)

    def test_open_map_rectangles_leave_one_component(self):
        grid = make_large.open_grid(120, 120, random.Random(5), rectangles=25, side=(3, 30))
        self.assertEqual(components(grid), 1)
        self.assertNotIn(make_large.BLOCKED, grid[0] + grid[-1])

    def test_the_same_seed_gives_the_same_starts_all_distinct_and_free(self):
        grid = make_large.open_grid(80, 80, random.Random(1), rectangles=10, side=(3, 20))
        starts = make_large.seeded_starts(grid, 40, random.Random(9))
        self.assertEqual(starts, make_large.seeded_starts(grid, 40, random.Random(9)))
        self.assertEqual(len(set(starts)), 40)
        self.assertTrue(all(grid[r][c] == make_large.FREE for r, c in starts))


class Variants(unittest.TestCase):
    CELLS = ["." * 30 for _ in range(20)]

    def test_a_holed_map_loses_a_fifth_or_more_and_keeps_one_region(self):
        holed = make_variants.holed(self.CELLS, random.Random(4))
        free = sum(row.count(".") for row in holed)
        self.assertLessEqual(free, 600 - 120)
        self.assertGreater(free, 300)
        grid = [bytearray(row.encode()) for row in holed]
        self.assertEqual(components(grid), 1)

    def test_the_same_seed_gives_the_same_request_with_distinct_free_starts(self):
        one = make_variants.request_of({}, self.CELLS, 12, random.Random("a/1"))
        self.assertEqual(one, make_variants.request_of({}, self.CELLS, 12, random.Random("a/1")))
        starts = [tuple(robot["start"]) for robot in one["robots"]]
        self.assertEqual(len(set(starts)), 12)
        self.assertTrue(all(self.CELLS[r][c] == "." for r, c in starts))


if __name__ == "__main__":
    unittest.main()
