"""scipy's own tests for PoissonDisk (class TestPoisson of scipy/stats/tests/test_qmc.py,
with those it inherits from QMCEngineTests), pointed at poisson_lab.qmc.PoissonDisk.

The tests scipy itself skips for PoissonDisk stay skipped (test_bounds: 100 dimensions;
test_fast_forward and test_sample: not applicable to a recursive process). The README lists
the differences.
"""

import pytest

test_qmc = pytest.importorskip(
    "scipy.stats.tests.test_qmc", reason="scipy's test suite needs scipy"
)

from poisson_lab import qmc  # noqa: E402


class TestPoissonLab(test_qmc.TestPoisson):
    qmce = qmc.PoissonDisk

    @pytest.mark.parametrize("optimization", ["random-CD", "lloyd"])
    def test_optimizers(self, optimization):
        metric = {
            "random-CD": test_qmc.qmc.discrepancy,
            "lloyd": lambda sample: -test_qmc._l1_norm(sample),
        }[optimization]
        test_qmc.QMCEngineTests.test_optimizers(self, optimization, metric)
