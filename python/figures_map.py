"""The book's asserted figures, by id, and the test lines that assert them: one list.

Each figure that a page of the book (docs/) calls asserted or tested is wrapped there in
`<span id="fig-ID">...</span>`. `python python/figures_map.py` writes docs/asserted.md, the
map from each id to its page, the test and the line that asserts it, finding the page by the
id and the test by the line's text; tests/python/test_figures_map.py checks every entry: the
id stands once in the book, its span still states the figure, and the test file still holds
the line, in the named test. Prose edits around a span, and lines moved within a test, break
nothing."""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "docs"
MAP = BOOK / "asserted.md"

# (id, what the book states inside that id's span, verbatim; the test file; the text of the
# line that asserts it)
FIGURES = [
    ('reference-bound',
     "a test checks that a fresh run reproduces them within 1e-6 of each signal's range",
     'tests/python/test_main_job.py', 'REFERENCE_BOUND = 1e-6'),
    ('reference-bound',
     "a test checks that a fresh run reproduces them within 1e-6 of each signal's range",
     'tests/python/test_main_job.py', 'assert reference_failures(fresh, ref) == []'),
    ('tolerance-pressure-bound',
     'stay within 5e-6 of their range of a tight run',
     'tests/solver.rs', 'const POLICY_PRESSURE_BOUND: f64 = 5e-6;'),
    ('tolerance-events-located',
     'and port breakpoint of the tight run is located',
     'tests/solver.rs', 'assert_eq!(missed, 0, "{name}: events of the tight run not located");'),
    ('attempts-per-call',
     'One `fmi2DoStep` takes at most 50 000 solver step attempts',
     'tests/hardening.rs', 'const MAX_ATTEMPTS_PER_CALL: i64 = 50_000;'),
    ('attempts-bad-input',
     "at most 50 000 solver attempts per call, the look-ahead's retry included",
     'tests/hardening.rs', 'attempts <= MAX_ATTEMPTS_PER_CALL,'),
    ('attempts-exact',
     '`solverSteps + solverRejected` grow by exactly 50 000',
     'tests/hardening.rs', 'assert_eq!(attempts, MAX_ATTEMPTS_PER_CALL);'),
    ('tolerance-clamped',
     'clamped to [1e-12, 1e-2]: the run does the same work as at the bound',
     'tests/hardening.rs', 'for (absurd, bound, other, h) in [(1e-300, 1e-12, 1e-11, 1e-2), (0.5, 1e-2, 1e-3, 1.0)] {'),
    ('tolerance-clamped',
     'clamped to [1e-12, 1e-2]: the run does the same work as at the bound',
     'tests/hardening.rs', 'assert_eq!(clamped, at_bound, "tolerance {absurd} against {bound}");'),
    ('not-finite-error',
     '`fmi2Error` with a logged error naming it, never the NaN with OK',
     'tests/hardening.rs', 'assert_eq!(answers_not_finite(s, &errors, "T2"), Ok(()), "{}", out[0]);'),
    ('me-on-cs-refused',
     'a model-exchange function on a co-simulation instance',
     'shell/conformance/tests.rs', 'assert_eq!(s, Status::Error, "{f} in phase {phase}");'),
    ('mass-bound',
     'below 5e-11 of the air handled, asserted in `tests/mass.rs`',
     'tests/mass.rs', 'const MASS_BOUND: f64 = 5e-11;'),
    ('soak-mass-p1',
     'the mass balance below 5e-11, `p1` at most 12.51 bar',
     'tests/soak.rs', 'assert!(r.imbalance < 5e-11, "mass imbalance {:e}", r.imbalance);'),
    ('soak-mass-p1',
     'the mass balance below 5e-11, `p1` at most 12.51 bar',
     'tests/soak.rs', 'r.p1.1 <= 12.51 && r.p2.1 <= r.p1.1,'),
    ('soak-reservoir',
     'reservoir within 8.48-8.65 bar once it reached the target',
     'tests/soak.rs', 'r.reservoir.0 >= 8.48 && r.reservoir.1 <= 8.65,'),
    ('soak-memory',
     'memory flat within 1 MiB',
     'tests/soak.rs', 'r.rss_max_kib <= r.rss_warm_kib + 1024,'),
    ('directional-deviation',
     'The worst relative deviation is 4.4e-7 (asserted at most 1e-6)',
     'tests/directional.rs', 'assert!(worst <= 1e-6, "{worst:e}: {worst_at}");'),
    ('linear-b-rows',
     'the zero rows of `B` and its current row against (43) to\n1e-9 relative',
     'tests/python/test_linear.py', 'assert rel <= 1e-9'),
    ('linear-eigenvalues',
     'at most 1e-12 of the largest |lambda|',
     'tests/python/test_linear.py', 'assert lam.real.max() <= 1e-12 * np.abs(lam).max(), lam'),
    ('exchange-rtol-multiple',
     'The test asserts at most 500 rtol for every signal and run',
     'tests/python/test_exchange.py', 'MULTIPLE = 500'),
    ('exchange-opening',
     'At 1e-8 it opens 3 us early, with 181 000 steps and 6.3 s (asserted within 10 us)',
     'tests/python/test_exchange.py', 'assert abs(t_me - t_cs) < 10e-6'),
    ('system-c1-band',
     'The tests assert the band (target +- 500 mbar once first reached)',
     'tests/python/test_system.py', 'assert after.min() >= 8.0e5 and after.max() <= 9.0e5'),
    ('system-jacobi-libcosim',
     'agreement within 100 mbar of the Jacobi run at 1 ms for the Jacobi master at 10 ms and\nlibcosim',
     'tests/python/test_system.py', 'assert diff.max() < 100e2, f"{key}: {what}: {diff.max() / 100:.1f} mbar"'),
    ('system-air',
     'a mass balance within 1e-4 of the delivered\nair in every run',
     'tests/python/test_system.py', 'assert abs(residue) < 1e-4 * delivered'),
    ('system-air-transit',
     'asserted to 1e-6 of the delivered, and below 1e-4 in\nevery run',
     'tests/python/test_system.py', 'assert abs(residue - transit) < 1e-6 * delivered'),
    ('system-jacobi-libcosim',
     'agreement within 100 mbar of the Jacobi run at 1 ms for the Jacobi master at 10 ms and\nlibcosim',
     'tests/python/test_system.py', 'bound = 100e2 if label == "J10" else GAUSS_SEIDEL_BOUND'),
    ('system-gauss-seidel',
     'within 300 mbar for Gauss-Seidel',
     'tests/python/test_system.py', 'GAUSS_SEIDEL_BOUND = 300e2'),
    ('platforms-linux-bits',
     "The two Linux binaries give the same bits as the native x86-64\nbuild on the paper's three cases (asserted)",
     'tests/python/test_platforms.py', 'assert text == native[name][2]'),
    ('platforms-win64-bound',
     'the pressures stay within 5e-6 of their range of the\nLinux results (asserted',
     'tests/python/test_platforms.py', 'WIN64_BOUND = 5e-6'),
    ('platforms-companions-bits',
     'the same bits everywhere (win64 included)',
     'tests/python/test_platforms.py', 'assert win_text == text, f"{name}: the win64 binary\'s results differ from linux64\'s"'),
    ('coupling-step-count',
     '(asserted within 1.3)',
     'tests/coupling.rs', 'let bound = 1.3 * points.max(held.counters[0] as f64);'),
    ('coupling-tolerance',
     "agree with the run at a ten times smaller\ntolerance within 1e-4 of each pressure's range",
     'tests/coupling.rs', 'if dev > 1e-4 {'),
    ('coupling-tolerance',
     "agree with the run at a ten times smaller\ntolerance within 1e-4 of each pressure's range",
     'tests/python/test_coupling.py', 'assert dev <= 1e-4, f"{label}: {k} differs from the rtol 1e-7 run by {dev:.2e} of its range"'),
    ('alloc-none',
     'a point allocates nothing (`tests/alloc.rs`',
     'tests/alloc.rs', 'assert_eq!(allocations, 0, "{allocations} allocations in 3000 points");'),
    ('dependencies-perturbed',
     'a test that perturbs every input at 500 random states (`tests/model.rs`)',
     'tests/model.rs', 'missing.is_empty() && extra.is_empty(),'),
    ('scenarios-switched-inputs',
     'give a switched input as duplicated time stamps (fmpy interpolates linearly otherwise); see\n`tests/python/test_scenarios.py`',
     'tests/python/test_scenarios.py', 'assert band_failures(scn, res) == []'),
    ('identify-three-sigma',
     'asserts two noise seeds of each, every estimate within 3 standard errors of the truth',
     'tests/python/test_identify.py', 'assert abs(z) <= 3.0, f"{k}: {z:+.2f} standard errors from the truth"'),
    ('four-fill-up-balance',
     'each with the gallery within 0.6 % of its seated force balance at that instant (MODEL.md; asserted within 1 %)',
     'tests/python/test_four_circuits.py', 'assert abs(p1 - balance) <= 0.01 * balance'),
    ('four-c1',
     'the target (80.81 s) until the break, brake applications included (asserted within +- 500 mbar)',
     'tests/python/test_four_circuits.py', 'assert np.all(np.abs(p[held] - TARGET) <= C1_BAND), c'),
    ('four-coupling',
     "Every reservoir stays within 100 mbar of the project's Jacobi master at 1 ms at every 10 ms point of the 150 s under the Jacobi master, Gauss-Seidel in the `.ssd`'s order and libcosim at 10 ms (asserted)",
     'tests/python/test_four_circuits.py', 'assert worst <= COUPLING_BOUND, (master, key, at)'),
    ('four-intact-circuits',
     'asserted: the intact circuits at or above 5.00 bar less 100 mbar',
     'tests/python/test_four_circuits.py', 'assert p[released].min() >= closing - 100e2, c'),
    ('four-air',
     'unaccounted for (the air in transit between FMUs over the last step; asserted below 1e-4)',
     'tests/python/test_four_circuits.py', 'assert abs(residue) < 1e-4 * delivered'),
    ('release-dead-time',
     'releases of 10 to 30 ms admit nothing, and from 10 bar on the piston lifts 38 to 45 ms after `U` drops',
     'tests/python/test_release.py', 'assert 0.038 <= r.lift_delay <= 0.045, r'),
    ('release-dead-time',
     'releases of 10 to 30 ms admit nothing, and from 10 bar on the piston lifts 38 to 45 ms after `U` drops',
     'tests/python/test_release.py', 'assert all(abs(r.increment) < 100.0 for r in row), [r.increment for r in row]'),
    ('release-finest-step',
     "at 10 bar the 40 ms release admits a few mbar and the 50 ms one more than C1's whole band (1.07 bar); from 11 bar on the 40 ms release admits 0.08 to 0.43 bar",
     'tests/python/test_release.py', 'assert length == pytest.approx(0.05) and 1.0e5 < step < 1.15e5, finest[10e5]'),
    ('release-finest-step',
     "at 10 bar the 40 ms release admits a few mbar and the 50 ms one more than C1's whole band (1.07 bar); from 11 bar on the 40 ms release admits 0.08 to 0.43 bar",
     'tests/python/test_release.py', 'assert length == pytest.approx(0.04) and 0.05e5 < step < 0.45e5, (supply, finest[supply])'),
    ('release-sensitivity',
     '+-10 % of the magnet valve\'s reluctance `RMC1` takes the 40 ms release at 11.5 bar from 0.16 bar to nothing, or to 0.5 bar',
     'tests/python/test_release.py', 'assert 0.4e5 < high.increment < 0.65e5'),
    ('control-reservoir-less',
     'once the target is first reached (26.99 s), the circuit stays within 8.22-8.84 bar at 10 ms and 8.22-8.80 bar at 1 ms coupling, against 8.37-11.50 and 8.37-11.64 bar under the on/off limiter',
     'tests/python/test_control.py', 'assert TARGET - C1_BAND <= lo and hi <= TARGET + C1_BAND, (lo, hi)'),
    ('control-reservoir-less',
     'once the target is first reached (26.99 s), the circuit stays within 8.22-8.84 bar at 10 ms and 8.22-8.80 bar at 1 ms coupling, against 8.37-11.50 and 8.37-11.64 bar under the on/off limiter',
     'tests/python/test_control.py', 'assert lhi > TARGET + C1_BAND + 0.5e5, lhi'),
    ('control-shipped',
     'the reservoir stays within 8.22-8.80 bar once the target is first reached, against 8.21-8.91 bar under the limiter',
     'tests/python/test_control.py', 'assert chi - clo <= lhi - llo + 1e2, (bands,)'),
    ('control-gauss-seidel',
     'the controller holds 8.23-8.83 bar, against 8.37-10.80 bar under the on/off limiter',
     'tests/python/test_control.py', 'assert TARGET - C1_BAND <= lo and hi <= TARGET + C1_BAND, (label, lo, hi)'),
    ('control-orifice',
     '8.10-8.91 bar under Jacobi at 10 ms and at 1 ms and under Gauss-Seidel at 10 ms',
     'tests/python/test_control.py', 'assert TARGET - C1_BAND <= lo and hi <= TARGET + C1_BAND, (label, lo, hi)'),
    ('c2-class-finest',
     '190 of 500',
     'tests/python/test_c2_classes.py', 'assert counts == STATED, counts'),
    ('c2-class-sizing',
     '22 of 500',
     'tests/python/test_c2_classes.py', 'assert counts == STATED, counts'),
    ('c2-class-dead-time',
     '55 of 500',
     'tests/python/test_c2_classes.py', 'assert counts == STATED, counts'),
    ('isolation-declared',
     'Circuit 3 is declared broken at 101.02 s, its break at 100 s',
     'tests/python/test_isolation.py', 'assert LEAK_AT + LEAK_TEST <= declared[3] <= LEAK_AT + LEAK_TEST + 0.05, declared[3]'),
    ('isolation-intact',
     'circuits 1 and 2 stay within 8.03-8.43 bar, brake applications included',
     'tests/python/test_isolation.py', 'assert TARGET - C1_BAND <= p.min() and p.max() <= TARGET + C1_BAND'),
    ('isolation-couplings',
     'circuits 1 and 2 within 8.03-8.43 bar, no false alarm',
     'tests/python/test_isolation.py', 'assert TARGET - C1_BAND <= p.min() and p.max() <= TARGET + C1_BAND'),
    ('isolation-false-alarms',
     'No intact circuit is declared broken',
     'tests/python/test_isolation.py', 'assert not any(r[f"controller{i}.isolated"].any() for i in (1, 2, 4))'),
    ('isolation-false-alarms',
     'The longest test lasted 0.35 s of the 1 s',
     'tests/python/test_isolation.py', 'assert 0.1 < longest < 0.5 * LEAK_TEST'),
    ('rt-instructions',
     'within 250 000 instructions',
     'tests/python/test_real_time.py', 'assert found["on"][0] <= 250_000 and found["on"][1] <= BUDGET, found'),
    ('rt-attempts',
     "more than the budget's 4 solver attempts",
     'tests/real_time.rs', 'worst <= real_time_budget(h) && worst <= 12,'),
    ('rt-attempts',
     "more than the budget's 4 solver attempts",
     'tests/python/test_real_time.py', 'assert attempts.max() <= BUDGET, attempts.max()'),
    ('rt-allocations',
     'no call allocates',
     'tests/real_time.rs', 'assert_eq!(allocations, 0, "{name} at {h} s: {allocations} allocations");'),
    ('rt-accuracy',
     "within 1 % of each signal's range at every communication point",
     'tests/real_time.rs', 'p1 <= 0.01 && p2 <= 0.01,'),
    ('rt-accuracy',
     "within 1 % of each signal's range at every communication point",
     'tests/python/test_real_time.py', 'assert worst["p1"][0] <= 0.01 and worst["p2"][0] <= 0.01, worst'),
    ('rt-openings',
     "as many as the reference's, each within 0.2 ms of it",
     'tests/real_time.rs', 'assert!(shift <= 2e-4, "{name} at {h} s: an opening {shift} s off");'),
    ('rt-openings',
     "as many as the reference's, each within 0.2 ms of it",
     'tests/python/test_real_time.py', 'assert max(shifts) <= 2e-4, (ours, theirs)'),
    ('rt-coupled',
     'the compressor\'s load and unload instants lie within 10 ms of the run with the setting off',
     'tests/python/test_system.py', 'assert np.abs(changes[0] - changes[1]).max() <= 0.01 + 1e-9'),
    ('rt-fmi3',
     'the same bits as FMI 2.0',
     'tests/python/test_real_time.py', 'assert a.tobytes() == b.tobytes(), what'),
]

HEADER = """# What the tests assert

Each figure that this book calls asserted or tested carries an id, and the test line that
asserts it at that figure. Generated by `python python/figures_map.py` from its list
`FIGURES`; `tests/python/test_figures_map.py` checks every row: the id stands once in the
book and its span still states the figure, and the named test still holds the line. Each
link leads to the figure in its page.

| figure | the book states | asserted in | by the line |
|---|---|---|---|
"""

SPAN = re.compile(r'<span id="fig-([a-z0-9-]+)">(.*?)</span>', re.S)


def flat(text):
    """Whitespace-insensitive: the book wraps its lines anywhere."""
    return re.sub(r"\s+", " ", text).strip()


def spans():
    """{id: [(page, text of its span)]} over every page of the book."""
    found = {}
    for page in sorted(BOOK.glob("*.md")):
        if page == MAP:
            continue
        for m in SPAN.finditer(page.read_text()):
            found.setdefault(m.group(1), []).append((page.name, m.group(2)))
    return found


DEF = re.compile(r"^(\s*)(?:async\s+)?(?:def|fn)\s+(\w+)")


def test_of(path, text):
    """The test function that holds the line `text` of `path` (stripped): the function around
    it, or for a constant at module level the first function that uses the constant."""
    lines = (ROOT / path).read_text().splitlines()
    hits = [i for i, line in enumerate(lines) if line.strip() == text]
    if not hits:
        raise ValueError(f"{path}: no line is `{text}`")
    i = hits[0]
    own = DEF.match(lines[i])
    if own:
        return own.group(2)
    indent = len(lines[i]) - len(lines[i].lstrip())
    if indent > 0:
        for j in range(i, -1, -1):
            m = DEF.match(lines[j])
            if m and len(m.group(1)) < indent:
                return m.group(2)
    m = re.match(r"^(?:pub\s+)?(?:const|static)?\s*([A-Z_][A-Z0-9_]*)\s*[:=]", text)
    if m:
        name = m.group(1)
        # a test function that uses it, else any function (the hardening tests are generic
        # functions that a macro makes tests of)
        users = []
        current = None
        for j, line in enumerate(lines):
            d = DEF.match(line)
            if d:
                is_test = d.group(2).startswith("test_") or any(
                    "#[test]" in lines[k] for k in range(max(0, j - 3), j))
                current = (not is_test, d.group(2))
                if re.search(rf"\b{name}\b", line) and current not in users:
                    users.append(current)  # a default argument
            elif line[:1] not in ("", " ", "\t"):
                current = None  # back at module level: the function ended
            elif current and re.search(rf"\b{name}\b", line) and current not in users:
                users.append(current)
        if users:
            return min(users)[1] if any(not u[0] for u in users) else users[0][1]
    raise ValueError(f"{path}: no test holds `{text}`")


def failures():
    """Why each entry of FIGURES does not hold (an empty list when all do)."""
    found = spans()
    out = []
    for fid, said, path, text in FIGURES:
        where = found.get(fid, [])
        if len(where) != 1:
            out.append(f"fig-{fid}: stands {len(where)} times in the book, not once")
            continue
        if flat(said) not in flat(where[0][1]):
            out.append(f"fig-{fid} ({where[0][0]}) no longer states: {flat(said)}")
        try:
            test_of(path, text)
        except ValueError as e:
            out.append(f"fig-{fid}: {e}")
    listed = {fid for fid, *_ in FIGURES}
    out += [f"fig-{fid} ({w[0][0]}) is in the book but not in FIGURES" for fid, w in found.items()
            if fid not in listed]
    return out


def cell(text):
    return flat(text).replace("|", "\\|")


def table():
    found = spans()
    rows = []
    for fid, said, path, text in FIGURES:
        page = found[fid][0][0]
        rows.append(f"| [{fid}]({page}#fig-{fid}) | {cell(said)} | `{path}` `{test_of(path, text)}` "
                    f"| `{cell(text)}` |")
    return HEADER + "\n".join(rows) + "\n"


if __name__ == "__main__":
    problems = failures()
    if problems:
        sys.exit("\n".join(problems))
    MAP.write_text(table())
    print(f"wrote {MAP} ({len(FIGURES)} rows)", file=sys.stderr)
