"""sweep_stats.py: Holm's adjustment, the censoring-aware order of a pair, and
the choice of test when runs hit the step limit."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "ground_world", "plots"))
import sweep_stats as st  # noqa: E402


def rows(values, finished=None):
    finished = finished or [True] * len(values)
    return [{"seed": i, "m": v, "finished": f} for i, (v, f) in enumerate(zip(values, finished))]


class HolmTest(unittest.TestCase):
    def test_adjusts_in_order_and_keeps_none(self):
        self.assertEqual(st.holm([0.01, 0.04, None, 0.03]), [0.03, 0.06, None, 0.06])

    def test_is_monotone_and_capped_at_one(self):
        adjusted = st.holm([0.5, 0.2, 0.9])
        for got, want in zip(adjusted, [1.0, 0.6, 1.0]):
            self.assertAlmostEqual(got, want)


class CertainOrderTest(unittest.TestCase):
    def test_an_unfinished_value_is_a_lower_bound(self):
        self.assertEqual(st.certain_order(5, True, 7, True), -1)
        self.assertEqual(st.certain_order(5, True, 7, False), -1)  # b is at least 7
        self.assertEqual(st.certain_order(8, True, 7, False), 0)   # b may end below 8
        self.assertEqual(st.certain_order(8, False, 7, True), 1)
        self.assertEqual(st.certain_order(1, False, 2, False), 0)


class PairedTest(unittest.TestCase):
    def test_all_finished_uses_wilcoxon(self):
        r = st.decide([st.paired(rows([1, 2, 3, 4, 5, 6, 7, 8]),
                                 rows([2, 3, 5, 6, 8, 9, 10, 12]), "m")])[0]
        self.assertEqual(r["test"], "Wilcoxon")
        self.assertEqual(r["verdict"], "a lower")
        self.assertEqual(r["a_unfinished"], 0)

    def test_step_limit_values_are_not_ranked(self):
        # b's two unfinished runs carry huge values set by the step limit; the
        # censoring-aware sign test counts them only as "b is worse".
        a = rows([10, 11, 12, 13, 14, 15, 16, 17])
        b = rows([11, 12, 13, 14, 15, 16, 900, 950], [True] * 6 + [False, False])
        r = st.decide([st.paired(a, b, "m")])[0]
        self.assertEqual(r["test"], "sign (censored)")
        self.assertEqual((r["a_certainly_lower"], r["b_certainly_lower"]), (8, 0))
        self.assertEqual(r["b_unfinished"], 2)
        self.assertEqual(r["verdict"], "a lower")

    def test_holm_decides_the_family(self):
        strong = st.paired(rows(list(range(8))), rows([x + 1 for x in range(8)]), "m")
        weak = st.paired(rows([1, 2, 3, 4, 5, 6, 7, 8]), rows([2, 1, 4, 3, 6, 7, 8, 9]), "m")
        fam = st.decide([strong, weak])
        self.assertGreaterEqual(fam[0]["p_holm"], fam[0]["p"])
        self.assertGreaterEqual(fam[1]["p_holm"], fam[1]["p"])


if __name__ == "__main__":
    unittest.main()
