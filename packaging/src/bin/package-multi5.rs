//! `package-multi5`: writes `target/fmu/MultiCircuitValve5.fmu`, five protection valve
//! elements on one inlet gallery, for Linux x86-64, Windows x86-64 and Linux aarch64 (usage in
//! `packaging::package`).

use multi_circuit_valve::MultiCircuitValve5;

const ABOUT: &str = "<h2>What the model is</h2>\n<p>The multi-circuit protection valve of a truck's air-processing unit for five circuits: five elements of the electronically actuated protection valve (the project's model of record, each with its own parameters: spring and preset, diameters, volumes, magnet valve) on one inlet gallery, which takes the compressor's flow and temperature (<code>sigmaC</code>, <code>TC</code>) and whose pressure <code>gallery.p1</code> goes back to the compressor's delivery input. It is <code>MultiCircuitValve</code> with a fifth element: the same variables, value references and behaviour, element 5's at 5000 and up. Each element's input chamber is the gallery (<code>gallery.V1</code>, its surface and heat-transfer coefficient); its output chamber, control chamber, piston and magnet valve are its own, and so is its circuit port: by pressure (<code>element[i].circuitPort = 2</code>: its line to the circuit's reservoir inside, <code>element[i].pCircuit</code> in, <code>element[i].sigmaCircuitStep</code> out to the circuit's flow input) or by flow (<code>circuitPort = 1</code>: <code>element[i].sigmaS</code> in, for a circuit without a reservoir whose line is the element's output chamber). Every element's magnet-valve voltage <code>element[i].U</code> is an input.</p>\n<h2>Why one FMU</h2>\n<p>The gallery is a few litres shared by every open element: nothing slow lies between them to cut at, and a gallery coupled between FMUs at a 10 ms step rings by bars. The part integrates the gallery with its elements in one stiff Rosenbrock solver (Rodas5P, exact Jacobians by dual numbers) with every element's located events, and is cut from its circuits at their reservoirs.</p>\n<h2>Its variables</h2>\n<p>The part's own (the supply and environment inputs, the gallery, the solver counters) lie below value reference 1000; element <code>i</code>'s at <code>1000*i</code> plus the offset of its group (inputs from 0, states from 10, start parameters from 30, outputs from 40, the ports' masses from 90, the port's step outputs at 97 and 98, parameters from 100 in the model of record's order). The air is accounted for: the part's air changes by <code>mSupply</code> less every element's <code>mCircuit</code>, <code>mExhaust</code> and <code>mLeak</code>.</p>\n";

fn main() {
    packaging::package::main::<MultiCircuitValve5>(
        "multi_circuit_valve5",
        &packaging::binaries::EVERY_PLATFORM,
        "fmus/multi5/modelDescription.xml",
        ABOUT,
        None,
    );
}
