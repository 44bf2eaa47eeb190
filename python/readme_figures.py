"""The README's asserted figures and the test lines that assert them, as one list.

`python python/readme_figures.py` writes the table of tests/README.md from FIGURES, finding
each test line by its text; tests/python/test_readme_figures.py checks that every entry holds:
the README still states the figure, and the cited line of the test still asserts it."""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "tests" / "README.md"

# (what the README states, verbatim; the test file; the text of the line that asserts it)
FIGURES = [
    ("a test checks that a fresh run reproduces them within 1e-6 of each signal's range",
     "tests/python/test_main_job.py", "REFERENCE_BOUND = 1e-6"),
    ("a test checks that a fresh run reproduces them within 1e-6 of each signal's range",
     "tests/python/test_main_job.py", "assert reference_failures(fresh, ref) == []"),
    ("stay within 5e-6 of their range of a tight run",
     "tests/solver.rs", "const POLICY_PRESSURE_BOUND: f64 = 5e-6;"),
    ("and port breakpoint of the tight run is located",
     "tests/solver.rs", 'assert_eq!(missed, 0, "{name}: events of the tight run not located");'),
    ("One `fmi2DoStep` takes at most 50 000 solver step attempts",
     "tests/hardening.rs", "const MAX_ATTEMPTS_PER_CALL: i64 = 50_000;"),
    ("at most 50 000 solver attempts per call, the look-ahead's retry included",
     "tests/hardening.rs", "attempts <= MAX_ATTEMPTS_PER_CALL,"),
    ("`solverSteps + solverRejected` grow by exactly 50 000",
     "tests/hardening.rs", "assert_eq!(attempts, MAX_ATTEMPTS_PER_CALL);"),
    ("clamped to [1e-12, 1e-2]: the run does the same work as at the bound",
     "tests/hardening.rs", "for (absurd, bound, other, h) in [(1e-300, 1e-12, 1e-11, 1e-2), (0.5, 1e-2, 1e-3, 1.0)] {"),
    ("clamped to [1e-12, 1e-2]: the run does the same work as at the bound",
     "tests/hardening.rs", 'assert_eq!(clamped, at_bound, "tolerance {absurd} against {bound}");'),
    ("`fmi2Error` with a logged error naming it, never the NaN with OK",
     "tests/hardening.rs", 'assert_eq!(answers_not_finite(s, &errors, "T2"), Ok(()), "{}", out[0]);'),
    ("a model-exchange function on a co-simulation instance",
     "shell/conformance/tests.rs", 'assert_eq!(s, Status::Error, "{f} in phase {phase}");'),
    ("below 5e-11 of the air handled, asserted in `tests/mass.rs`",
     "tests/mass.rs", "const MASS_BOUND: f64 = 5e-11;"),
    ("the mass balance below 5e-11, `p1` at most 12.51 bar",
     "tests/soak.rs", 'assert!(r.imbalance < 5e-11, "mass imbalance {:e}", r.imbalance);'),
    ("the mass balance below 5e-11, `p1` at most 12.51 bar",
     "tests/soak.rs", "r.p1.1 <= 12.51 && r.p2.1 <= r.p1.1,"),
    ("reservoir within 8.48-8.65 bar once it reached the target",
     "tests/soak.rs", "r.reservoir.0 >= 8.48 && r.reservoir.1 <= 8.65,"),
    ("memory flat within 1 MiB",
     "tests/soak.rs", "r.rss_max_kib <= r.rss_warm_kib + 1024,"),
    ("The worst relative deviation is 4.4e-7 (asserted at most 1e-6)",
     "tests/directional.rs", 'assert!(worst <= 1e-6, "{worst:e}: {worst_at}");'),
    ("the zero rows of `B` and its current row against (43) to\n1e-9 relative",
     "tests/python/test_linear.py", "assert rel <= 1e-9"),
    ("at most 1e-12 of the largest |lambda|",
     "tests/python/test_linear.py", "assert lam.real.max() <= 1e-12 * np.abs(lam).max(), lam"),
    ("The test asserts at most 500 rtol for every signal and run",
     "tests/python/test_exchange.py", "MULTIPLE = 500"),
    ("At 1e-8 it opens 3 us early, with 181 000 steps and 6.3 s (asserted within 10 us)",
     "tests/python/test_exchange.py", "assert abs(t_me - t_cs) < 10e-6"),
    ("The tests assert the band (target +- 500 mbar once first reached)",
     "tests/python/test_system.py", "assert after.min() >= 8.0e5 and after.max() <= 9.0e5"),
    ("agreement within 100 mbar of the Jacobi run at 1 ms for the Jacobi master at 10 ms and\nlibcosim",
     "tests/python/test_system.py", 'assert diff.max() < 100e2, f"{key}: {what}: {diff.max() / 100:.1f} mbar"'),
    ("a mass balance within 1e-4 of the delivered\nair in every run",
     "tests/python/test_system.py", "assert abs(residue) < 1e-4 * delivered"),
    ("asserted to 1e-6 of the delivered, and below 1e-4 in\nevery run",
     "tests/python/test_system.py", "assert abs(residue - transit) < 1e-6 * delivered"),
    ("agreement within 100 mbar of the Jacobi run at 1 ms for the Jacobi master at 10 ms and\nlibcosim",
     "tests/python/test_system.py", "bound = 100e2 if label == \"J10\" else GAUSS_SEIDEL_BOUND"),
    ("within 300 mbar for Gauss-Seidel",
     "tests/python/test_system.py", "GAUSS_SEIDEL_BOUND = 300e2"),
    ("The two Linux binaries give the same bits as the native x86-64\nbuild on the paper's three cases (asserted)",
     "tests/python/test_platforms.py", "assert text == native[name][2]"),
    ("the pressures stay within 5e-6 of their range of the\nLinux results (asserted",
     "tests/python/test_platforms.py", "WIN64_BOUND = 5e-6"),
    ("the same bits everywhere (win64 included)",
     "tests/python/test_platforms.py", 'assert win_text == text, f"{name}: the win64 binary\'s results differ from linux64\'s"'),
    ("(asserted within 1.3)",
     "tests/coupling.rs", "let bound = 1.3 * points.max(held.counters[0] as f64);"),
    ("agree with the run at a ten times smaller\ntolerance within 1e-4 of each pressure's range",
     "tests/coupling.rs", "if dev > 1e-4 {"),
    ("agree with the run at a ten times smaller\ntolerance within 1e-4 of each pressure's range",
     "tests/python/test_coupling.py", 'assert dev <= 1e-4, f"{label}: {k} differs from the rtol 1e-7 run by {dev:.2e} of its range"'),
    ("a point allocates nothing (`tests/alloc.rs`",
     "tests/alloc.rs", 'assert_eq!(allocations, 0, "{allocations} allocations in 3000 points");'),
    ("a test that perturbs every input at 500 random states (`tests/model.rs`)",
     "tests/model.rs", "fn declared_dependencies_are_what_the_equations_give() {"),
    ("give a switched input as duplicated time stamps (fmpy interpolates linearly otherwise); see\n`tests/python/test_scenarios.py`",
     "tests/python/test_scenarios.py", "assert band_failures(scn, res) == []"),
    ("asserts two noise seeds of each, every estimate within 3 standard errors of the truth",
     "tests/python/test_identify.py", 'assert abs(z) <= 3.0, f"{k}: {z:+.2f} standard errors from the truth"'),
    ("each with the gallery within 0.6 % of its seated force balance at that instant (MODEL.md; asserted within 1 %)",
     "tests/python/test_four_circuits.py", "assert abs(p1 - balance) <= 0.01 * balance"),
    ("the target (80.74 s) until the break, brake applications included (asserted within +- 500 mbar)",
     "tests/python/test_four_circuits.py", "assert np.all(np.abs(p[held] - TARGET) <= C1_BAND), c"),
    ("asserted: the intact circuits at or above 5.00 bar less 100 mbar",
     "tests/python/test_four_circuits.py", "assert p[released].min() >= closing - 100e2, c"),
    ("unaccounted for (the air in transit between FMUs over the last step; asserted below 1e-4)",
     "tests/python/test_four_circuits.py", "assert abs(residue) < 1e-4 * delivered"),
]

HEADER = """# What the tests assert

Each figure that the README calls asserted or tested, and the test line that asserts it at
that figure. Generated by `python python/readme_figures.py` from its list `FIGURES`;
`tests/python/test_readme_figures.py` checks every row: the README still states the figure,
and the cited line still holds the assertion.

| the README states | asserted at | by the line |
|---|---|---|
"""


def flat(text):
    """Whitespace-insensitive: the README wraps its lines anywhere."""
    return re.sub(r"\s+", " ", text).strip()


def line_of(path, text):
    """1-based number of the first line of `path` that is `text` (stripped), or an error."""
    lines = (ROOT / path).read_text().splitlines()
    hits = [i + 1 for i, line in enumerate(lines) if line.strip() == text]
    if not hits:
        raise ValueError(f"{path}: no line is `{text}`")
    return hits[0]


def cell(text):
    return flat(text).replace("|", "\\|")


def table():
    rows = []
    for said, path, text in FIGURES:
        n = line_of(path, text)
        rows.append(f"| {cell(said)} | `{path}:{n}` | `{cell(text)}` |")
    return HEADER + "\n".join(rows) + "\n"


def rows_of(markdown):
    """(README text, path, line number, line text) of each row of the table."""
    out = []
    for line in markdown.splitlines():
        m = re.match(r"^\| (.+) \| `([^`:]+):(\d+)` \| `(.+)` \|$", line)
        if m:
            unescape = lambda s: s.replace("\\|", "|")  # noqa: E731
            out.append((unescape(m.group(1)), m.group(2), int(m.group(3)), unescape(m.group(4))))
    return out


if __name__ == "__main__":
    TABLE.write_text(table())
    print(f"wrote {TABLE} ({len(FIGURES)} rows)", file=sys.stderr)
