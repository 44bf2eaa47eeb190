"""Systems of systems/ made from another one, so that the two cannot drift apart:
`four-circuits-isolating` is `four-circuits` with a `PressureController` (its leak watch on)
in each `PressureLimiter`'s place, reading the gallery as its supply; `five-circuits` is
`four-circuits` on the five-element valve with a fifth circuit. A test checks that the
committed `.ssd` is what this makes; `python -m pvfmu.variants` writes it again.
"""

import re
import sys

from .system import SYSTEMS

# what each controller fills: circuits 1 to 3 a 20 L reservoir and its 1 L brake chamber;
# circuit 4 its 0.5 L line (element 4's output chamber) and the consumers' 0.1 L
CIRCUIT_VOLUMES = {1: 0.021, 2: 0.021, 3: 0.021, 4: 0.0006}

def controller(name, parameters, outputs=("U",)):
    """A `PressureController` component of an `.ssd`: reading `pMeasured` and `pSupply`,
    giving `outputs`, with `parameters` bound (a float as `ssv:Real`, a bool as
    `ssv:Boolean`)."""
    def value(v):
        return f'<ssv:Boolean value="{str(v).lower()}"/>' if isinstance(v, bool) else f'<ssv:Real value="{v}"/>'
    kinds = {"isolated": "Boolean"}
    connectors = "".join(
        f'          <ssd:Connector name="{c}" kind="{kind}"><ssc:{kinds.get(c, "Real")}/></ssd:Connector>\n'
        for c, kind in [("pMeasured", "input"), ("pSupply", "input"), *((o, "output") for o in outputs)])
    bound = "".join(f'                  <ssv:Parameter name="{k}">{value(v)}</ssv:Parameter>\n'
                    for k, v in parameters.items())
    return (f'''      <ssd:Component name="{name}" source="resources/PressureController.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
{connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{name}">
                <ssv:Parameters>
{bound}                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
''')


LIMITER = re.compile(
    r'      <ssd:Component name="limiter(\d)" source="resources/PressureLimiter.fmu".*?</ssd:Component>\n',
    re.S)


def parameter(block, name):
    return re.search(rf'<ssv:Parameter name="{name}"><ssv:Real value="([^"]+)"/>', block).group(1)


def isolating(text):
    """The four-circuit system's `.ssd` text with controllers in the limiters' places."""
    def replace(m):
        i = int(m.group(1))
        return controller(f"controller{i}", {
            "pMeasured": "100000.0", "pSupply": "100000.0", "target": parameter(m.group(0), "target"),
            "samplePeriod": parameter(m.group(0), "samplePeriod"), "circuitVolume": CIRCUIT_VOLUMES[i],
            "isolate": True}, outputs=("U", "isolated"))
    text, n = LIMITER.subn(replace, text)
    assert n == len(CIRCUIT_VOLUMES), n
    text = re.sub(r'(end|start)Element="limiter(\d)"', r'\1Element="controller\2"', text)
    supply = "".join(
        f'      <ssd:Connection startElement="valve" startConnector="gallery.p1" '
        f'endElement="controller{i}" endConnector="pSupply"/>\n' for i in CIRCUIT_VOLUMES)
    text = text.replace("    </ssd:Connections>", supply + "    </ssd:Connections>")
    text = text.replace('name="FourCircuits"', 'name="FourCircuitsIsolating"')
    head = ("<!-- Made by `python -m pvfmu.variants` from systems/four-circuits (do not edit): the\n"
            "     same system with a PressureController in each limiter's place, its leak watch on\n"
            "     (isolate = true) and the gallery as its supply, so that the broken trailer line is\n"
            "     declared broken and its element held shut (issue 32). -->\n")
    return text.replace("<ssd:SystemStructureDescription", head + "<ssd:SystemStructureDescription", 1)


# element 5's spring preset: it lifts at 7.5 bar (MODEL.md's static opening with p2 = p3 =
# 1 bar), after element 4's 7.0 bar and below the limiters' 8.5 bar target; the presets are
# linear in the opening pressure (element 1's lifts at 6.0 bar)
PRESET_6_BAR = 0.01007927643026725
ELEMENT5_OPENING = 7.5e5
FIVE_LEAK_AT, FIVE_STOP = 150.0, 200.0


def five_circuits(text):
    """The four-circuit system's `.ssd` text on the five-element valve: a fifth circuit (a
    20 L reservoir by pressure, no brake applications: a parking-brake circuit, say) with its
    limiter, on element 5."""
    text = text.replace('source="resources/MultiCircuitValve.fmu"', 'source="resources/MultiCircuitValve5.fmu"')
    connectors = "".join(
        f'          <ssd:Connector name="element[5].{n}" kind="{k}"><ssc:Real/></ssd:Connector>\n'
        for n, k in [("U", "input"), ("TS", "input"), ("pCircuit", "input"), ("sigmaCircuitNext", "output")])
    anchor = '          <ssd:Connector name="gallery.p1" kind="output"><ssc:Real/></ssd:Connector>\n'
    assert anchor in text
    text = text.replace(anchor, connectors + anchor, 1)
    preset = PRESET_6_BAR * (ELEMENT5_OPENING - 1e5) / (6e5 - 1e5)
    bindings = "".join(
        f'                  <ssv:Parameter name="element[5].{n}">{v}</ssv:Parameter>\n'
        for n, v in [("x0PV", f'<ssv:Real value="{preset!r}"/>'), ("p2Start", '<ssv:Real value="100000.0"/>'),
                     ("p3Start", '<ssv:Real value="100000.0"/>'), ("circuitPort", '<ssv:Integer value="2"/>'),
                     ("pCircuit", '<ssv:Real value="100000.0"/>')])
    anchor = '                  <ssv:Parameter name="element[4].sigmaS"><ssv:Real value="0.0"/></ssv:Parameter>\n'
    assert anchor in text
    text = text.replace(anchor, anchor + bindings, 1)
    circuit = re.search(r'      <ssd:Component name="circuit1".*?</ssd:Component>\n', text, re.S).group(0)
    circuit5 = re.sub(r'\s*<ssv:Parameter name="brake(Period|Duration|First)">.*?</ssv:Parameter>', "", circuit)
    circuit5 = circuit5.replace('"circuit1"', '"circuit5"')
    limiter = re.search(r'      <ssd:Component name="limiter1".*?</ssd:Component>\n', text, re.S).group(0)
    limiter5 = limiter.replace('"limiter1"', '"limiter5"')
    text = text.replace("    </ssd:Elements>", circuit5 + limiter5 + "    </ssd:Elements>", 1)
    wires = "".join(f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>\n'
                    for a, b, c, d in [("valve", "element[5].sigmaCircuitNext", "circuit5", "sigmaValve"),
                                       ("circuit5", "pReservoir", "valve", "element[5].pCircuit"),
                                       ("circuit5", "TS", "valve", "element[5].TS"),
                                       ("circuit5", "pReservoir", "limiter5", "pMeasured"),
                                       ("limiter5", "U", "valve", "element[5].U")])
    text = text.replace("    </ssd:Connections>", wires + "    </ssd:Connections>", 1)
    text = text.replace('name="FourCircuits"', 'name="FiveCircuits"')
    # five circuits take longer to fill: the trailer line breaks once all stand at their
    # target, and the run goes on as long after it as the four-circuit one does
    old = '<ssv:Parameter name="tLeak"><ssv:Real value="100.0"/></ssv:Parameter>'
    assert old in text
    text = text.replace(old, f'<ssv:Parameter name="tLeak"><ssv:Real value="{FIVE_LEAK_AT}"/></ssv:Parameter>')
    old = '<ssd:DefaultExperiment startTime="0" stopTime="150"/>'
    assert old in text
    text = text.replace(old, f'<ssd:DefaultExperiment startTime="0" stopTime="{FIVE_STOP:g}"/>')
    head = ("<!-- Made by `python -m pvfmu.variants` from systems/four-circuits (do not edit): the\n"
            "     same system on the five-element valve, MultiCircuitValve5, with a fifth circuit on\n"
            "     element 5 (a 20 L reservoir by pressure, no brake applications, its own limiter);\n"
            "     element 5's preset lifts it at 7.5 bar, after the other four. Five circuits fill\n"
            f"     later: the trailer line breaks at {FIVE_LEAK_AT:g} s, the run ends at {FIVE_STOP:g} s (issue 31). -->\n")
    return text.replace("<ssd:SystemStructureDescription", head + "<ssd:SystemStructureDescription", 1)


VARIANTS = {"four-circuits-isolating": ("four-circuits", isolating),
            "five-circuits": ("four-circuits", five_circuits)}


def made(name):
    base, make = VARIANTS[name]
    return make((SYSTEMS / base / "SystemStructure.ssd").read_text())


def main():
    for name in VARIANTS:
        out = SYSTEMS / name / "SystemStructure.ssd"
        out.parent.mkdir(exist_ok=True)
        out.write_text(made(name))
        print(f"wrote {out}")


if __name__ == "__main__":
    sys.exit(main())
