//! `modelDescription.xml` of FMI 2.0 ([`generate`]) and FMI 3.0 ([`generate3`]) from the
//! variable table; what the two standards write alike is written once.

use crate::units;
use fmi_shell::logger::all_categories;
use fmi_shell::model::{Exchange, Info};
use fmi_shell::variable::{
    indicator_name, Causality, EnumType, Initial, VarType, Variability, Variable, INDICATOR_VR0,
    TIME_VR,
};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// `generationTool`: the packaging that writes the description, not the model's crate.
const GENERATION_TOOL: &str = concat!("fmi-shell packaging ", env!("CARGO_PKG_VERSION"));

/// `<ModelStructure>` as 1-based variable indices.
pub struct Structure {
    /// every output, in variable order, with the knowns it depends on directly
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// every state derivative, in variable order, with the knowns it depends on directly
    pub derivatives: Vec<(usize, Vec<usize>)>,
    /// outputs and state derivatives computed at initialisation
    pub initial_unknowns: Vec<usize>,
}

pub fn structure<B>(vars: &[Variable<B>]) -> Structure {
    let index = |name: &str| vars.iter().position(|v| v.name == name).map(|i| i + 1);
    let (mut outputs, mut derivatives, mut initial_unknowns) = (Vec::new(), Vec::new(), Vec::new());
    for (i, v) in vars.iter().enumerate() {
        let output = v.causality == Causality::Output;
        if !output && v.derivative_of.is_none() {
            continue;
        }
        let mut deps: Vec<usize> = v.depends_on.iter().filter_map(|d| index(d)).collect();
        deps.sort_unstable();
        if output {
            outputs.push((i + 1, deps.clone()));
        }
        if v.derivative_of.is_some() {
            derivatives.push((i + 1, deps));
        }
        if v.initial == Initial::Calculated {
            initial_unknowns.push(i + 1);
        }
    }
    Structure {
        outputs,
        derivatives,
        initial_unknowns,
    }
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn real(x: f64) -> String {
    format!("{x:?}")
}

/// A variable's name, value reference, description, causality, variability and initial:
/// alike in both standards.
fn variable_attributes<B>(v: &Variable<B>) -> Vec<(&'static str, String)> {
    let mut attrs = vec![
        ("name", s(v.name)),
        ("valueReference", v.vr.to_string()),
        ("description", v.description.clone()),
        ("causality", s(causality(v.causality))),
        ("variability", s(variability(v.variability))),
    ];
    match v.initial {
        Initial::Unset => {}
        Initial::Exact => attrs.push(("initial", s("exact"))),
        Initial::Calculated => attrs.push(("initial", s("calculated"))),
    }
    attrs
}

/// A Real's unit, display unit, range, nominal and start: alike in both standards.
fn real_attributes<B>(v: &Variable<B>) -> Vec<(&'static str, String)> {
    let mut ta = Vec::new();
    if !v.unit.is_empty() {
        ta.push(("unit", s(v.unit)));
        if let Some(d) = v.display_unit {
            ta.push(("displayUnit", s(d)));
        }
    }
    for (name, value) in [("min", v.min), ("max", v.max), ("nominal", v.nominal)] {
        if let Some(value) = value {
            ta.push((name, real(value)));
        }
    }
    if let Some(st) = v.start {
        ta.push(("start", real(st)));
    }
    ta
}

/// An Integer's, Boolean's or Enumeration's declared type, range and start: alike in both
/// standards (the element's name is each standard's).
fn discrete_attributes<B>(v: &Variable<B>) -> Vec<(&'static str, String)> {
    let mut ta = Vec::new();
    if let Some(t) = v.declared {
        ta.push(("declaredType", s(t.name)));
    }
    if v.ty == VarType::Integer {
        for (name, value) in [("min", v.min), ("max", v.max)] {
            if let Some(value) = value {
                ta.push((name, format!("{}", value as i64)));
            }
        }
    }
    if let Some(st) = v.start {
        let text = match v.ty {
            VarType::Boolean => s(if st != 0.0 { "true" } else { "false" }),
            _ => format!("{}", st as i64),
        };
        ta.push(("start", text));
    }
    ta
}

/// The enumeration types the table declares, each once, in table order of first use.
fn enumeration_types<B>(vars: &[Variable<B>]) -> Vec<&'static EnumType> {
    let mut types: Vec<&'static EnumType> = Vec::new();
    for t in vars.iter().filter_map(|v| v.declared) {
        if !types.iter().any(|u| u.name == t.name) {
            types.push(t);
        }
    }
    types
}

/// `<TypeDefinitions>` of the enumerations, if any: FMI 2.0 wraps each in a `SimpleType`,
/// FMI 3.0 names it an `EnumerationType`.
fn type_definitions<B>(x: &mut Xml, vars: &[Variable<B>], fmi3: bool) -> Result<(), String> {
    let types = enumeration_types(vars);
    if types.is_empty() {
        return Ok(());
    }
    x.open("TypeDefinitions", &[])?;
    for t in types {
        let attrs = [("name", s(t.name)), ("description", s(t.description))];
        if fmi3 {
            x.open("EnumerationType", &attrs)?;
        } else {
            x.open("SimpleType", &attrs)?;
            x.open("Enumeration", &[])?;
        }
        for item in t.items {
            x.empty(
                "Item",
                &[
                    ("name", s(item.name)),
                    ("value", item.value.to_string()),
                    ("description", s(item.description)),
                ],
            )?;
        }
        if fmi3 {
            x.close("EnumerationType")?;
        } else {
            x.close("Enumeration")?;
            x.close("SimpleType")?;
        }
    }
    x.close("TypeDefinitions")
}

struct Xml(Writer<Vec<u8>>);

impl Xml {
    fn element<'a>(name: &'a str, attrs: &[(&str, String)]) -> BytesStart<'a> {
        let mut e = BytesStart::new(name);
        for (k, v) in attrs {
            e.push_attribute((*k, v.as_str()));
        }
        e
    }
    fn open(&mut self, name: &str, attrs: &[(&str, String)]) -> Result<(), String> {
        self.0
            .write_event(Event::Start(Self::element(name, attrs)))
            .map_err(|e| e.to_string())
    }
    fn empty(&mut self, name: &str, attrs: &[(&str, String)]) -> Result<(), String> {
        self.0
            .write_event(Event::Empty(Self::element(name, attrs)))
            .map_err(|e| e.to_string())
    }
    fn close(&mut self, name: &str) -> Result<(), String> {
        self.0
            .write_event(Event::End(BytesEnd::new(name)))
            .map_err(|e| e.to_string())
    }
}

fn s(x: &str) -> String {
    x.to_string()
}

/// What an FMU offers beyond values: `providesDirectionalDerivative`,
/// `maxOutputDerivativeOrder="1"`, and the model-exchange sizes of a model that offers it.
#[derive(Clone, Copy, Debug)]
pub struct Offers {
    pub directional: bool,
    pub output_derivatives: bool,
    pub exchange: Option<Exchange>,
    /// FMI 3.0 co-simulation with Event Mode, a step ending early at an event
    pub event_mode: bool,
}

impl Offers {
    /// What the model `M` offers.
    pub fn of<M: fmi_shell::Model>() -> Self {
        Offers {
            directional: M::DIRECTIONAL_DERIVATIVES,
            output_derivatives: M::OUTPUT_DERIVATIVES,
            exchange: M::MODEL_EXCHANGE,
            event_mode: M::EVENT_MODE,
        }
    }
}

/// The declaration and the opened `<fmiModelDescription>`: the standard's version, its
/// identity attribute (`guid` or `instantiationToken`) and value, and what only it has.
fn root(
    info: &Info,
    (version, identity, value): (&str, &str, &str),
    extra: &[(&str, String)],
) -> Result<Xml, String> {
    let mut x = Xml(Writer::new_with_indent(Vec::new(), b' ', 2));
    x.0.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .map_err(|e| e.to_string())?;
    let mut attrs = vec![
        ("fmiVersion", s(version)),
        ("modelName", s(info.identifier)),
        (identity, s(value)),
        ("description", s(info.description)),
        ("author", s(info.author)),
        ("version", s(info.version)),
        ("license", s(info.license)),
        ("generationTool", s(GENERATION_TOOL)),
        ("variableNamingConvention", s("structured")),
    ];
    attrs.extend(extra.iter().cloned());
    x.open("fmiModelDescription", &attrs)?;
    Ok(x)
}

/// `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`: alike in both standards.
fn common_parts<B>(
    x: &mut Xml,
    info: &Info,
    vars: &[Variable<B>],
    extra_units: &[&'static str],
    fmi3: bool,
) -> Result<(), String> {
    // Units: every one the table uses, in table order of first use.
    let mut used: Vec<&str> = extra_units.to_vec();
    for v in vars {
        if !v.unit.is_empty() && !used.contains(&v.unit) {
            used.push(v.unit);
        }
    }
    x.open("UnitDefinitions", &[])?;
    for name in &used {
        let u = units::find(name).ok_or_else(|| format!("unit {name:?} has no SI definition"))?;
        x.open("Unit", &[("name", s(u.name))])?;
        let mut base = Vec::new();
        for (k, e) in [
            ("kg", u.kg),
            ("m", u.m),
            ("s", u.s),
            ("A", u.a),
            ("K", u.k),
            ("rad", u.rad),
        ] {
            if e != 0 {
                base.push((k, e.to_string()));
            }
        }
        x.empty("BaseUnit", &base)?;
        for (dname, factor) in u.display {
            x.empty(
                "DisplayUnit",
                &[("name", s(dname)), ("factor", real(*factor))],
            )?;
        }
        x.close("Unit")?;
    }
    x.close("UnitDefinitions")?;
    type_definitions(x, vars, fmi3)?;

    x.open("LogCategories", &[])?;
    for c in all_categories(info.log_categories) {
        let name = c.name.to_str().map_err(|e| e.to_string())?;
        x.empty(
            "Category",
            &[("name", s(name)), ("description", s(c.description))],
        )?;
    }
    x.close("LogCategories")?;

    let d = info.default_experiment;
    // Whole numbers without a fraction, others in exponent form: "0", "20", "1e-6".
    let short = |x: f64| {
        if x == x.trunc() && x.abs() < 1e15 {
            format!("{}", x as i64)
        } else {
            format!("{x:e}")
        }
    };
    x.empty(
        "DefaultExperiment",
        &[
            ("startTime", short(d.start)),
            ("stopTime", short(d.stop)),
            ("tolerance", short(d.tolerance)),
            ("stepSize", short(d.step)),
        ],
    )?;

    Ok(())
}

/// The FMI 2.0 XML text for the given table and GUID and what the FMU offers.
pub fn generate<B>(
    info: &Info,
    vars: &[Variable<B>],
    guid: &str,
    offers: Offers,
) -> Result<String, String> {
    let Offers {
        directional,
        output_derivatives,
        exchange,
        ..
    } = offers;
    let indicators = exchange.map_or(0, |e| e.indicators).to_string();
    let mut x = root(
        info,
        ("2.0", "guid", guid),
        &[("numberOfEventIndicators", indicators)],
    )?;
    let flag = |b: bool| s(if b { "true" } else { "false" });
    // What the two interfaces say alike, around what each says of its own.
    let tail = [
        ("canBeInstantiatedOnlyOncePerProcess", s("false")),
        ("canNotUseMemoryManagementFunctions", s("true")),
        ("canGetAndSetFMUstate", s("true")),
        ("canSerializeFMUstate", s("true")),
        ("providesDirectionalDerivative", flag(directional)),
    ];
    let exchange_own = [("completedIntegratorStepNotNeeded", s("false"))];
    let cosimulation_own = [
        ("canHandleVariableCommunicationStepSize", s("true")),
        ("canInterpolateInputs", s("false")),
        (
            "maxOutputDerivativeOrder",
            s(if output_derivatives { "1" } else { "0" }),
        ),
        ("canRunAsynchronuously", s("false")),
    ];
    let interfaces = [
        ("ModelExchange", exchange.is_some(), &exchange_own[..]),
        ("CoSimulation", true, &cosimulation_own[..]),
    ];
    for (element, offered, own) in interfaces {
        if !offered {
            continue;
        }
        let mut attrs = vec![
            ("modelIdentifier", s(info.identifier)),
            ("needsExecutionTool", s("false")),
        ];
        attrs.extend(own.iter().cloned());
        attrs.extend(tail.iter().cloned());
        x.empty(element, &attrs)?;
    }

    common_parts(&mut x, info, vars, &[], false)?;

    model_variables2(&mut x, vars)?;
    model_structure(&mut x, vars, false, 0)?;
    x.close("fmiModelDescription")?;
    let mut text = String::from_utf8(x.0.into_inner()).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

/// The FMI 3.0 XML text for the given table and instantiation token and what the FMU offers:
/// typed variables (`Float64`, `Int32`), the independent variable `time`, `ModelStructure` by
/// value reference, model exchange with its event indicators as variables, and the
/// co-simulation capabilities of FMI 3.0 (Event Mode and early return at events where the
/// model offers them).
pub fn generate3<B>(
    info: &Info,
    vars: &[Variable<B>],
    token: &str,
    offers: Offers,
) -> Result<String, String> {
    let mut x = root(info, ("3.0", "instantiationToken", token), &[])?;
    let flag = |b: bool| s(if b { "true" } else { "false" });
    // What the two interfaces say alike, after what each says first.
    let shared = [
        ("modelIdentifier", s(info.identifier)),
        ("needsExecutionTool", s("false")),
        ("canBeInstantiatedOnlyOncePerProcess", s("false")),
        ("canGetAndSetFMUState", s("true")),
        ("canSerializeFMUState", s("true")),
        ("providesDirectionalDerivatives", flag(offers.directional)),
        ("providesAdjointDerivatives", flag(offers.directional)),
        ("providesPerElementDependencies", s("false")),
    ];
    let indicators = offers.exchange.map_or(0, |e| e.indicators);
    if offers.exchange.is_some() {
        let mut attrs = shared.to_vec();
        attrs.extend([
            ("needsCompletedIntegratorStep", s("true")),
            ("providesEvaluateDiscreteStates", s("false")),
        ]);
        x.empty("ModelExchange", &attrs)?;
    }
    let mut cosimulation = shared.to_vec();
    cosimulation.extend([
        ("canHandleVariableCommunicationStepSize", s("true")),
        (
            "maxOutputDerivativeOrder",
            s(if offers.output_derivatives { "1" } else { "0" }),
        ),
        ("providesIntermediateUpdate", s("false")),
        ("mightReturnEarlyFromDoStep", flag(offers.event_mode)),
        ("canReturnEarlyAfterIntermediateUpdate", s("false")),
        ("hasEventMode", flag(offers.event_mode)),
        ("providesEvaluateDiscreteStates", s("false")),
    ]);
    x.empty("CoSimulation", &cosimulation)?;
    // `time` (FMI 3.0's independent variable) is in seconds.
    common_parts(&mut x, info, vars, &["s"], true)?;

    model_variables3(&mut x, vars, indicators)?;
    model_structure(&mut x, vars, true, indicators)?;
    x.close("fmiModelDescription")?;
    let mut text = String::from_utf8(x.0.into_inner()).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

/// FMI 2.0's `<ModelVariables>`: a `ScalarVariable` each, its type's element inside, after a
/// comment with its index (what `ModelStructure` names it by).
fn model_variables2<B>(x: &mut Xml, vars: &[Variable<B>]) -> Result<(), String> {
    x.open("ModelVariables", &[])?;
    for (i, v) in vars.iter().enumerate() {
        x.0.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
            " index {} ",
            i + 1
        ))))
        .map_err(|e| e.to_string())?;
        x.open("ScalarVariable", &variable_attributes(v))?;
        let mut ta = Vec::new();
        match v.ty {
            VarType::Real => {
                ta.extend(real_attributes(v));
                if let Some(state) = v.derivative_of {
                    let i = vars
                        .iter()
                        .position(|w| w.name == state)
                        .ok_or_else(|| format!("{}: no state {state:?}", v.name))?;
                    ta.push(("derivative", (i + 1).to_string()));
                }
                x.empty("Real", &ta)?;
            }
            VarType::Integer | VarType::Boolean | VarType::Enumeration => {
                ta.extend(discrete_attributes(v));
                x.empty(&format!("{:?}", v.ty), &ta)?;
            }
        }
        x.close("ScalarVariable")?;
    }
    x.close("ModelVariables")
}

/// FMI 3.0's `<ModelVariables>`: the independent variable `time`, a typed element each, and
/// model exchange's event indicators as variables.
fn model_variables3<B>(x: &mut Xml, vars: &[Variable<B>], indicators: usize) -> Result<(), String> {
    let vr_of = |name: &str| vars.iter().find(|w| w.name == name).map(|w| w.vr);
    x.open("ModelVariables", &[])?;
    let reserved =
        |vr: u32| vr == TIME_VR || (INDICATOR_VR0..INDICATOR_VR0 + indicators as u32).contains(&vr);
    if let Some(v) = vars
        .iter()
        .find(|v| reserved(v.vr) || v.name == "time" || v.name.starts_with("eventIndicator"))
    {
        return Err(format!(
            "{} (value reference {}) takes a name or value reference FMI 3.0's time or event indicators have",
            v.name, v.vr
        ));
    }
    x.empty(
        "Float64",
        &[
            ("name", s("time")),
            ("valueReference", TIME_VR.to_string()),
            ("description", s("Simulation time: the FMU's clock")),
            ("causality", s("independent")),
            ("variability", s("continuous")),
            ("unit", s("s")),
        ],
    )?;
    for v in vars {
        let mut attrs = variable_attributes(v);
        match v.ty {
            VarType::Real => {
                attrs.extend(real_attributes(v));
                if let Some(state) = v.derivative_of {
                    let vr =
                        vr_of(state).ok_or_else(|| format!("{}: no state {state:?}", v.name))?;
                    attrs.push(("derivative", vr.to_string()));
                }
                x.empty("Float64", &attrs)?;
            }
            VarType::Integer | VarType::Boolean | VarType::Enumeration => {
                attrs.extend(discrete_attributes(v));
                let element = match v.ty {
                    VarType::Integer => "Int32",
                    VarType::Boolean => "Boolean",
                    _ => "Enumeration",
                };
                x.empty(element, &attrs)?;
            }
        }
    }
    for k in 0..indicators {
        x.empty(
            "Float64",
            &[
                ("name", indicator_name(k)),
                ("valueReference", (INDICATOR_VR0 + k as u32).to_string()),
                (
                    "description",
                    format!(
                        "model exchange's event indicator {} of {indicators}: its sign changes where the hybrid mode changes",
                        k + 1
                    ),
                ),
                ("causality", s("local")),
                ("variability", s("continuous")),
            ],
        )?;
    }
    x.close("ModelVariables")
}

/// `<ModelStructure>`, written once for both standards: FMI 2.0 names each unknown and
/// dependency by its 1-based index in `ModelVariables` inside the lists `Outputs`,
/// `Derivatives` and `InitialUnknowns`; FMI 3.0 by its value reference, an element per
/// unknown (`Output`, `ContinuousStateDerivative`, `InitialUnknown`, `EventIndicator`).
fn model_structure<B>(
    x: &mut Xml,
    vars: &[Variable<B>],
    fmi3: bool,
    indicators: usize,
) -> Result<(), String> {
    let name = |index: usize| -> Result<String, String> {
        if !fmi3 {
            return Ok(index.to_string());
        }
        let v = index.checked_sub(1).and_then(|i| vars.get(i));
        v.map(|v| v.vr.to_string())
            .ok_or_else(|| "an unknown outside the table".to_string())
    };
    let key = if fmi3 { "valueReference" } else { "index" };
    let st = structure(vars);
    x.open("ModelStructure", &[])?;
    let lists = [
        ("Outputs", "Output", &st.outputs),
        ("Derivatives", "ContinuousStateDerivative", &st.derivatives),
    ];
    for (list, element, unknowns) in lists {
        // The schema wants at least one Unknown in a list that is there.
        if unknowns.is_empty() {
            continue;
        }
        let element = if fmi3 { element } else { "Unknown" };
        if !fmi3 {
            x.open(list, &[])?;
        }
        for (index, deps) in unknowns {
            let deps = deps
                .iter()
                .map(|d| name(*d))
                .collect::<Result<Vec<_>, _>>()?;
            let mut attrs = vec![(key, name(*index)?), ("dependencies", deps.join(" "))];
            if !deps.is_empty() {
                let kinds = vec!["dependent"; deps.len()];
                attrs.push(("dependenciesKind", kinds.join(" ")));
            }
            x.empty(element, &attrs)?;
        }
        if !fmi3 {
            x.close(list)?;
        }
    }
    if !st.initial_unknowns.is_empty() {
        let element = if fmi3 { "InitialUnknown" } else { "Unknown" };
        if !fmi3 {
            x.open("InitialUnknowns", &[])?;
        }
        for index in &st.initial_unknowns {
            // No dependencies attribute: "may depend on all knowns", never a wrong list.
            x.empty(element, &[(key, name(*index)?)])?;
        }
        if !fmi3 {
            x.close("InitialUnknowns")?;
        }
    }
    for k in 0..indicators {
        let vr = INDICATOR_VR0 + k as u32;
        x.empty("EventIndicator", &[("valueReference", vr.to_string())])?;
    }
    x.close("ModelStructure")
}
