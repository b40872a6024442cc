//! The model's interface as plain data: what `modelDescription.xml` says.
//!
//! Build one [`ModelDescription`] per model (e.g. in a `std::sync::OnceLock`),
//! check it with [`ModelDescription::validate`] (the wrapper also does so at
//! every `fmi2Instantiate`) and write it with [`ModelDescription::to_xml`].
//!
//! Value references are unique per base type: Real, Integer (which includes
//! Enumeration, accessed with `fmi2Get/SetInteger`) and Boolean. Aliases are
//! not supported. The `ModelStructure` (outputs, derivatives, initial
//! unknowns) is derived, never written by hand; dependencies are omitted
//! (= depends on all knowns).

/// A log category the model may log to (in addition to the wrapper's own,
/// see [`crate::logging::BUILTIN_CATEGORIES`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

impl LogCategory {
    pub fn new(name: impl Into<String>, description: impl Into<String>) -> Self {
        LogCategory { name: name.into(), description: description.into() }
    }
}

/// Exponents of the SI base units, plus `factor` and `offset`:
/// `value_in_SI = factor * value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
    pub factor: f64,
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        BaseUnit { kg: 0, m: 0, s: 0, a: 0, k: 0, mol: 0, cd: 0, rad: 0, factor: 1.0, offset: 0.0 }
    }
}

/// `display_value = factor * value + offset`.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayUnit {
    pub name: String,
    pub factor: f64,
    pub offset: f64,
}

/// One `<Unit>` of `<UnitDefinitions>`. `base_unit: None` means "base units unknown".
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Unit {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

impl Unit {
    pub fn new(name: impl Into<String>, base_unit: BaseUnit) -> Self {
        Unit { name: name.into(), base_unit: Some(base_unit), display_units: Vec::new() }
    }
    /// Adds a display unit (`display = factor * value + offset`).
    pub fn display(mut self, name: impl Into<String>, factor: f64, offset: f64) -> Self {
        self.display_units.push(DisplayUnit { name: name.into(), factor, offset });
        self
    }
}

/// One item of an enumeration type.
#[derive(Debug, Clone, PartialEq)]
pub struct EnumItem {
    pub name: String,
    pub value: i32,
    pub description: String,
}

/// An enumeration `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EnumType {
    pub name: String,
    pub description: String,
    pub items: Vec<EnumItem>,
}

impl EnumType {
    pub fn new(name: impl Into<String>, description: impl Into<String>) -> Self {
        EnumType { name: name.into(), description: description.into(), items: Vec::new() }
    }
    pub fn item(mut self, name: impl Into<String>, value: i32, description: impl Into<String>) -> Self {
        self.items.push(EnumItem { name: name.into(), value, description: description.into() });
        self
    }
}

/// `<DefaultExperiment>`; every attribute is optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

impl DefaultExperiment {
    pub fn new(start_time: f64, stop_time: f64, step_size: f64) -> Self {
        DefaultExperiment {
            start_time: Some(start_time),
            stop_time: Some(stop_time),
            tolerance: None,
            step_size: Some(step_size),
        }
    }
}

/// `variableNamingConvention`. With `Structured`, [`ModelDescription::validate`]
/// checks names against the standard's grammar (`a.b[1]`, `der(x)`, `'quoted name'`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NamingConvention {
    #[default]
    Flat,
    Structured,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// Attributes of a Real variable.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Real {
    pub quantity: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// If this variable is `der(x)`: the **value reference** of the Real state `x`
    /// (written to XML as `x`'s 1-based index, as the standard wants).
    pub derivative: Option<u32>,
}

/// Attributes of an Integer variable.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Integer {
    pub quantity: Option<String>,
    pub start: Option<i32>,
    pub min: Option<i32>,
    pub max: Option<i32>,
}

/// Attributes of a Boolean variable.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Boolean {
    pub start: Option<bool>,
}

/// Attributes of an Enumeration variable (accessed with `fmi2Get/SetInteger`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Enumeration {
    /// Name of an [`EnumType`] in [`ModelDescription::type_definitions`].
    pub type_name: String,
    pub start: Option<i32>,
}

/// The type of a variable, with its type-specific attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Real(Real),
    Integer(Integer),
    Boolean(Boolean),
    Enumeration(Enumeration),
}

/// The `fmi2Get/Set*` family a variable is accessed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
}

impl BaseType {
    pub fn as_str(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
        }
    }
}

impl Kind {
    pub fn base_type(&self) -> BaseType {
        match self {
            Kind::Real(_) => BaseType::Real,
            Kind::Integer(_) | Kind::Enumeration(_) => BaseType::Integer,
            Kind::Boolean(_) => BaseType::Boolean,
        }
    }
    pub fn type_name(&self) -> &'static str {
        match self {
            Kind::Real(_) => "Real",
            Kind::Integer(_) => "Integer",
            Kind::Boolean(_) => "Boolean",
            Kind::Enumeration(_) => "Enumeration",
        }
    }
    pub fn has_start(&self) -> bool {
        match self {
            Kind::Real(r) => r.start.is_some(),
            Kind::Integer(i) => i.start.is_some(),
            Kind::Boolean(b) => b.start.is_some(),
            Kind::Enumeration(e) => e.start.is_some(),
        }
    }
}

/// A start (or min/max) value handed to the [`Variable`] builder methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl From<f64> for Start {
    fn from(v: f64) -> Self {
        Start::Real(v)
    }
}
impl From<i32> for Start {
    fn from(v: i32) -> Self {
        Start::Integer(v)
    }
}
impl From<bool> for Start {
    fn from(v: bool) -> Self {
        Start::Boolean(v)
    }
}

/// One `<ScalarVariable>`. Its 1-based position in [`ModelDescription::variables`]
/// is its index in the XML (which `<ModelStructure>` refers to).
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the standard's default for the causality/variability combination
    /// (see [`Variable::effective_initial`]).
    pub initial: Option<Initial>,
    pub kind: Kind,
}

/// Builders. They start from `causality = local`, `variability = continuous`
/// (Real) or `discrete` (others), no start value. Methods that do not fit
/// the variable's type (e.g. `unit` on a Boolean, `start(true)` on a Real)
/// panic: that is a bug in the model's description, found by its first test.
impl Variable {
    fn with_kind(name: impl Into<String>, value_reference: u32, kind: Kind) -> Self {
        let variability = if let Kind::Real(_) = kind { Variability::Continuous } else { Variability::Discrete };
        Variable {
            name: name.into(),
            value_reference,
            description: String::new(),
            causality: Causality::Local,
            variability,
            initial: None,
            kind,
        }
    }
    pub fn real(name: impl Into<String>, value_reference: u32) -> Self {
        Self::with_kind(name, value_reference, Kind::Real(Real::default()))
    }
    pub fn integer(name: impl Into<String>, value_reference: u32) -> Self {
        Self::with_kind(name, value_reference, Kind::Integer(Integer::default()))
    }
    pub fn boolean(name: impl Into<String>, value_reference: u32) -> Self {
        Self::with_kind(name, value_reference, Kind::Boolean(Boolean::default()))
    }
    pub fn enumeration(name: impl Into<String>, value_reference: u32, type_name: impl Into<String>) -> Self {
        Self::with_kind(
            name,
            value_reference,
            Kind::Enumeration(Enumeration { type_name: type_name.into(), start: None }),
        )
    }
    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = text.into();
        self
    }
    pub fn causality(mut self, causality: Causality) -> Self {
        self.causality = causality;
        self
    }
    pub fn variability(mut self, variability: Variability) -> Self {
        self.variability = variability;
        self
    }
    pub fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    /// Shorthand: `causality = parameter`, the given variability, start value.
    pub fn parameter(self, variability: Variability, start: impl Into<Start>) -> Self {
        self.causality(Causality::Parameter).variability(variability).start(start)
    }
    /// Shorthand: `causality = input`, start value.
    pub fn input(self, start: impl Into<Start>) -> Self {
        self.causality(Causality::Input).start(start)
    }
    /// Shorthand: `causality = output`.
    pub fn output(self) -> Self {
        self.causality(Causality::Output)
    }
    /// Sets the start value (an `i32` is accepted for a Real).
    pub fn start(mut self, value: impl Into<Start>) -> Self {
        let value = value.into();
        match (&mut self.kind, value) {
            (Kind::Real(r), Start::Real(v)) => r.start = Some(v),
            (Kind::Real(r), Start::Integer(v)) => r.start = Some(v as f64),
            (Kind::Integer(i), Start::Integer(v)) => i.start = Some(v),
            (Kind::Enumeration(e), Start::Integer(v)) => e.start = Some(v),
            (Kind::Boolean(b), Start::Boolean(v)) => b.start = Some(v),
            (kind, value) => {
                panic!("variable '{}': start {:?} does not fit a {} variable", self.name, value, kind.type_name())
            }
        }
        self
    }
    /// Sets `min` (Real or Integer).
    pub fn min(mut self, value: impl Into<Start>) -> Self {
        match (&mut self.kind, value.into()) {
            (Kind::Real(r), Start::Real(v)) => r.min = Some(v),
            (Kind::Real(r), Start::Integer(v)) => r.min = Some(v as f64),
            (Kind::Integer(i), Start::Integer(v)) => i.min = Some(v),
            (kind, value) => {
                panic!("variable '{}': min {:?} does not fit a {} variable", self.name, value, kind.type_name())
            }
        }
        self
    }
    /// Sets `max` (Real or Integer).
    pub fn max(mut self, value: impl Into<Start>) -> Self {
        match (&mut self.kind, value.into()) {
            (Kind::Real(r), Start::Real(v)) => r.max = Some(v),
            (Kind::Real(r), Start::Integer(v)) => r.max = Some(v as f64),
            (Kind::Integer(i), Start::Integer(v)) => i.max = Some(v),
            (kind, value) => {
                panic!("variable '{}': max {:?} does not fit a {} variable", self.name, value, kind.type_name())
            }
        }
        self
    }
    fn real_mut(&mut self, what: &str) -> &mut Real {
        match &mut self.kind {
            Kind::Real(r) => r,
            kind => panic!("variable '{}': {} needs a Real variable, not {}", self.name, what, kind.type_name()),
        }
    }
    pub fn unit(mut self, unit: impl Into<String>) -> Self {
        self.real_mut("unit").unit = Some(unit.into());
        self
    }
    pub fn display_unit(mut self, unit: impl Into<String>) -> Self {
        self.real_mut("displayUnit").display_unit = Some(unit.into());
        self
    }
    pub fn quantity(mut self, quantity: impl Into<String>) -> Self {
        match &mut self.kind {
            Kind::Real(r) => r.quantity = Some(quantity.into()),
            Kind::Integer(i) => i.quantity = Some(quantity.into()),
            kind => {
                panic!("variable '{}': quantity needs a Real or Integer variable, not {}", self.name, kind.type_name())
            }
        }
        self
    }
    pub fn nominal(mut self, nominal: f64) -> Self {
        self.real_mut("nominal").nominal = Some(nominal);
        self
    }
    /// Marks this variable as `der(state)`, `state` being the value reference of a Real state.
    pub fn derivative_of(mut self, state_value_reference: u32) -> Self {
        self.real_mut("derivative").derivative = Some(state_value_reference);
        self
    }

    /// `initial` as given, or else the standard's default for the causality and
    /// variability (FMI 2.0, section 2.2.7): `None` for inputs and the independent
    /// variable (they have no `initial`), `exact` for parameters and constants,
    /// `calculated` for everything else.
    pub fn effective_initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Input | Causality::Independent => None,
            _ => Some(self.initial.unwrap_or(match (self.causality, self.variability) {
                (_, Variability::Constant) | (Causality::Parameter, _) => Initial::Exact,
                _ => Initial::Calculated,
            })),
        }
    }

    pub fn base_type(&self) -> BaseType {
        self.kind.base_type()
    }
}

/// The allowed values of `initial` for a causality/variability combination
/// (FMI 2.0, section 2.2.7, the two tables). `None`: the combination is not
/// allowed at all. `Some(&[])`: allowed, but `initial` must not be given.
pub fn allowed_initials(causality: Causality, variability: Variability) -> Option<&'static [Initial]> {
    use Causality as C;
    use Initial::*;
    use Variability as V;
    match (causality, variability) {
        (C::Parameter, V::Fixed | V::Tunable) => Some(&[Exact]),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(&[Approx, Calculated]),
        (C::Input, V::Discrete | V::Continuous) => Some(&[]),
        (C::Output | C::Local, V::Constant) => Some(&[Exact]),
        (C::Local, V::Fixed | V::Tunable) => Some(&[Approx, Calculated]),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(&[Exact, Approx, Calculated]),
        (C::Independent, V::Continuous) => Some(&[]),
        _ => None,
    }
}

/// The whole interface of a model.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelDescription {
    pub model_name: String,
    /// Also the name of the shared library in `binaries/<platform>/`.
    pub model_identifier: String,
    pub guid: String,
    pub description: String,
    pub author: String,
    pub version: String,
    pub copyright: String,
    pub license: String,
    pub generation_tool: String,
    pub variable_naming_convention: NamingConvention,
    /// The model's own categories; the wrapper's built-in ones are added in the XML.
    pub log_categories: Vec<LogCategory>,
    pub unit_definitions: Vec<Unit>,
    pub type_definitions: Vec<EnumType>,
    pub variables: Vec<Variable>,
    pub default_experiment: Option<DefaultExperiment>,
}

impl ModelDescription {
    pub fn new(model_name: impl Into<String>, model_identifier: impl Into<String>, guid: impl Into<String>) -> Self {
        ModelDescription {
            model_name: model_name.into(),
            model_identifier: model_identifier.into(),
            guid: guid.into(),
            generation_tool: concat!("fmi2 (Rust) ", env!("CARGO_PKG_VERSION")).to_string(),
            ..Default::default()
        }
    }

    /// The variable of the given base type and value reference (linear search:
    /// for set-up code; the wrapper's hot path uses a precomputed table).
    pub fn variable(&self, base_type: BaseType, value_reference: u32) -> Option<&Variable> {
        self.variables.iter().find(|v| v.base_type() == base_type && v.value_reference == value_reference)
    }

    /// The variable with the given name.
    pub fn variable_by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// 0-based position of the Real variable with this value reference.
    pub(crate) fn real_position(&self, value_reference: u32) -> Option<usize> {
        self.variables.iter().position(|v| matches!(v.kind, Kind::Real(_)) && v.value_reference == value_reference)
    }

    /// `<ModelStructure><Outputs>`: 1-based indices of all variables with causality output.
    pub fn outputs(&self) -> Vec<usize> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect()
    }

    /// `<ModelStructure><Derivatives>`: 1-based indices of all Real variables with `derivative`.
    pub fn derivatives(&self) -> Vec<usize> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| matches!(&v.kind, Kind::Real(r) if r.derivative.is_some()))
            .map(|(i, _)| i + 1)
            .collect()
    }

    /// `<ModelStructure><InitialUnknowns>` (FMI 2.0, section 2.2.8), ascending:
    /// outputs with initial approx/calculated, all calculated parameters, and the
    /// continuous states and state derivatives with initial approx/calculated.
    pub fn initial_unknowns(&self) -> Vec<usize> {
        let not_exact = |v: &Variable| matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated));
        let mut set = vec![false; self.variables.len()];
        for (i, v) in self.variables.iter().enumerate() {
            if (v.causality == Causality::Output && not_exact(v)) || v.causality == Causality::CalculatedParameter {
                set[i] = true;
            }
            if let Kind::Real(Real { derivative: Some(state_vr), .. }) = &v.kind {
                if not_exact(v) {
                    set[i] = true;
                }
                if let Some(s) = self.real_position(*state_vr) {
                    if not_exact(&self.variables[s]) {
                        set[s] = true;
                    }
                }
            }
        }
        set.iter().enumerate().filter(|(_, &b)| b).map(|(i, _)| i + 1).collect()
    }
}
