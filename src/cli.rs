//! Command-line definitions (clap derive).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Exact algebraic Hopf-bifurcation (flutter) analysis of heated panels in supersonic flow,
/// after Cao & Yao (2019).
#[derive(Parser, Debug)]
#[command(
    name = "hopf",
    version,
    about,
    after_help = "Examples:\n  hopf paper\n  hopf hurwitz examples/panel-2mode.txt\n  hopf derive --modes 3 --format json\n  hopf flutter --config examples/paper.toml\n  hopf sweep --config examples/paper.toml --param thermal.delta_t --from 0 --to 0.6 --steps 31 --out out/sweep"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// The paper reproduced: every equation and number, the paper's value, ours, and the verdict.
    #[command(after_help = "Example:\n  hopf paper --format json > paper.json")]
    Paper(PaperArgs),
    /// Characteristic polynomial, Hurwitz minors and Hopf conditions of a matrix read from a file.
    #[command(
        after_help = "Examples:\n  hopf hurwitz examples/panel-2mode.txt --format json\n  hopf hurwitz --poly \"lambda^3 + a*lambda^2 + b*lambda + c\" --format smtlib --positive all\n\nFILE holds a square matrix, one row per line, entries separated by commas;\n`#` starts a comment. `lambda` is reserved for the characteristic polynomial."
    )]
    Hurwitz(HurwitzArgs),
    /// The flutter point: p1_cr and omega at given p2, R_T (or a CSV map over ranges), or the
    /// flutter speed of a physical panel described in a TOML file.
    #[command(
        after_help = "Examples:\n  hopf flutter --modes 2 --p2 1.25624 --rt 7.0761\n  hopf flutter --modes 4 --p2 0.1 --rt 0:30:301 --method eigen-brent > map.csv\n  hopf flutter --config examples/paper.toml\n  hopf flutter --config examples/titanium.toml --matched --format json\n\nA value is a number or a range start:stop:count (count points, ends included);\nranges give CSV with one row per (p2, R_T). With --config the panel, the flow and the\nnumber of modes come from the file (see examples/paper.toml)."
    )]
    Flutter(FlutterArgs),
    /// The flutter speed of a physical panel while one configuration value varies: CSV and SVG.
    #[command(
        after_help = "Examples:\n  hopf sweep --config examples/paper.toml --param thermal.delta_t --from 0 --to 0.6 --steps 31 --out out/sweep\n  hopf sweep --config examples/paper.toml --param flow.mach --from 2 --to 8 --steps 200 --out out/mach --shard 3/8\n  hopf sweep --merge --out out/mach\n\nWrites DIR/sweep.csv and DIR/sweep.svg. With --shard I/N only every N-th step (from step I)\nis computed, into DIR/sweep.shard-I-of-N.csv (the header in shard 1 only, so `cat` of the\nshards is a whole CSV); --merge then writes DIR/sweep.csv and DIR/sweep.svg from the shards."
    )]
    Sweep(SweepArgs),
    /// Generated code (Rust, C, Python, Julia) or LaTeX for the panel's formulas.
    #[command(after_help = "Example:\n  hopf codegen --lang c --modes 2 --what all > panel.c")]
    Codegen(CodegenArgs),
    /// Flutter point against the number of modes N = 1..M, with CSV and SVG plots.
    #[command(
        after_help = "Example:\n  hopf converge --max-modes 6 --p2 0.01 --rt 0 --out out/converge"
    )]
    Converge(ConvergeArgs),
    /// Characteristic polynomial and every Hurwitz minor of the N-mode panel Jacobian.
    #[command(after_help = "Example:\n  hopf derive --modes 3 --format json")]
    Derive(DeriveArgs),
    /// Limit cycles of the nonlinear N-mode panel past the flutter point: each p1 integrated
    /// until settled, its amplitude, peak deflection, period and kind of motion.
    #[command(
        after_help = "Example:\n  hopf lco --modes 4 --p2 1.25624 --rt 7.0761 --p1 200:400:41 --out out/lco\n\nSettling rule: chunks of 20 periods of the flutter mode; static when nothing moves,\nperiodic when the Poincare section (maxima of q1) closes with period k <= 4 and the range\nholds to 1e-4 (then integrated on until it holds to 1e-8, for the amplitude), non-periodic\nafter 200 chunks. Near onset (p1_cr < p1 <= 1.1 p1_cr) the\nnormal form's q1 amplitude is printed beside the simulated one."
    )]
    Lco(LcoArgs),
    /// The stability chart of the heated panel in the (p1, R_T) plane: flat and stable,
    /// buckled and static, limit-cycle flutter, non-periodic motion.
    #[command(
        after_help = "Examples:\n  hopf regions --modes 2 --p2 0.1 --p1 0:400:81 --rt 0:60:61 --out out/regions\n  hopf regions --modes 6 --p2 0.1 --p1 0:400:81 --rt 0:60:61 --out out/r6 --shard 2/4\n  hopf regions --merge --out out/r6\n\nEach cell is decided by the exact criterion (the flat panel's Routh-Hurwitz conditions) where\nit holds, by the continued buckled branch where that is stable, and by simulation elsewhere\n(see `hopf lco --help` for the settling rule). Writes DIR/regions.csv and DIR/regions.svg."
    )]
    Regions(RegionsArgs),
    /// A user's ODE model: exact Hopf conditions at its equilibrium, Hopf points with alpha and
    /// the first Lyapunov coefficient, or a two-parameter stability map.
    #[command(
        after_help = "Examples:\n  hopf model examples/models/brusselator.toml\n  hopf model examples/models/lorenz.toml --hopf r --from 1 --to 100 --format json\n  hopf model examples/models/brusselator.toml --hopf b --set a=1 --simulate\n  hopf model examples/models/selkov.toml --map a=0:0.14:400 --map b=0.05:1.2:400 --out out/selkov\n\nFILE is a TOML model (see examples/models/README.md) or an XPPAUT .ode file (read as\nwritten; its equilibrium comes from Newton's method started at `init`, so maps need a TOML\nmodel). Without --hopf or --map: the exact analysis (Jacobian at the equilibrium,\ncharacteristic polynomial, Hurwitz minors, Liu's conditions); for an XPPAUT file, the\nnumeric equilibrium and its eigenvalues, then the analysis of J(x, p) where f(x, p) = 0."
    )]
    Model(ModelArgs),
    /// The heated panel's Hopf (flutter) and fold (divergence) curves with their
    /// codimension-2 points, in the (R_T, p1) plane at one p2 or the (p1, p2) plane at one R_T.
    #[command(
        after_help = "Examples:\n  hopf curves --modes 2 --p2 0.1 --rt 0:60 --p1 0:400 --out out/curves\n  hopf curves --modes 3 --rt 10 --p1 0:400 --p2 0.01:2 --format json\n\nOne of --p2 and --rt is a number, the other two options are ranges LO:HI. The panel is\nwritten as a model (states q1..qN, v1..vN) and its exact minors derived under its weighted\nhomogeneity; the curves and points are those of `hopf model FILE --curve` (see\ndocs/guide/models.md). Writes DIR/curve.csv, DIR/points.json and DIR/curve.svg with --out.\nAt 7 and 8 modes (the (R_T, p1) plane, no --out) the stable window's end only: the\nBogdanov-Takens points det K = e_(N-1) = 0, exactly (docs/panel-beyond-hopf.md)."
    )]
    Curves(CurvesArgs),
}

#[derive(Args, Debug)]
pub struct CurvesArgs {
    /// Number of Galerkin modes N, 2 to 8 (at 7 and 8 only the window's end: the exact
    /// Bogdanov-Takens points, since the f64 tracer loses the Hopf curve there).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(2..=8))]
    pub modes: u32,
    /// Aerodynamic damping p2: a number, or LO:HI with --rt a number.
    #[arg(long, allow_hyphen_values = true)]
    pub p2: String,
    /// Aerodynamic pressure p1, LO:HI.
    #[arg(long, allow_hyphen_values = true)]
    pub p1: String,
    /// Thermal load R_T: LO:HI, or a number with --p2 LO:HI.
    #[arg(long, allow_hyphen_values = true)]
    pub rt: String,
    /// Directory for curve.csv, points.json and curve.svg (none written without it).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output format on stdout.
    #[arg(long, value_enum, default_value = "text")]
    pub format: PointFormat,
    /// Most terms one exact coefficient or minor may have.
    #[arg(long, default_value_t = 10_000_000,
          value_parser = clap::value_parser!(u64).range(1..))]
    pub max_terms: u64,
}

#[derive(Args, Debug)]
pub struct RegionsArgs {
    /// Number of Galerkin modes N.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub modes: u32,
    /// Aerodynamic damping p2 (dimensionless).
    #[arg(long, allow_hyphen_values = true, required_unless_present = "merge")]
    pub p2: Option<String>,
    /// The p1 values, start:stop:count.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "merge")]
    pub p1: Option<String>,
    /// The R_T values, start:stop:count.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "merge")]
    pub rt: Option<String>,
    /// Directory for regions.csv and regions.svg.
    #[arg(long)]
    pub out: PathBuf,
    /// Compute only every N-th R_T row, from row I (I/N).
    #[arg(long, conflicts_with = "merge")]
    pub shard: Option<String>,
    /// Merge the shards in --out into regions.csv and regions.svg.
    #[arg(long, conflicts_with_all = ["p2", "p1", "rt"])]
    pub merge: bool,
    /// Draw `hopf curves`' Hopf curves and codimension-2 points of the same box over the cells.
    #[arg(long, conflicts_with_all = ["merge", "shard"])]
    pub curves: bool,
}

#[derive(Args, Debug)]
pub struct LcoArgs {
    /// Number of Galerkin modes N.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub modes: u32,
    /// Aerodynamic damping p2 (dimensionless).
    #[arg(long, allow_hyphen_values = true)]
    pub p2: String,
    /// Thermal load R_T (dimensionless).
    #[arg(long, allow_hyphen_values = true)]
    pub rt: String,
    /// The p1 values: a number or a range start:stop:count.
    #[arg(long, allow_hyphen_values = true)]
    pub p1: String,
    /// Directory for lco.csv and lco.svg (none written without it).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Output format on stdout.
    #[arg(long, value_enum, default_value = "text")]
    pub format: PointFormat,
    /// Most integration steps per chunk of 20 periods; a point that needs more is undecided.
    #[arg(long, default_value_t = hopf_panel::lco::DEFAULT_CHUNK_STEPS,
          value_parser = clap::value_parser!(u32).range(1..=100_000_000))]
    pub max_steps: u32,
}

#[derive(Args, Debug)]
pub struct ModelArgs {
    /// The model file: TOML, or XPPAUT (.ode).
    pub file: PathBuf,
    /// Output format (text, latex or json; --hopf prints text or json).
    #[arg(long, value_enum, default_value = "text")]
    pub format: SymbolicFormat,
    /// Find every Hopf point along this parameter.
    #[arg(long, conflicts_with = "map")]
    pub hopf: Option<String>,
    /// A parameter value for --hopf, --map and --curve (overrides [values]); repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// With --format smtlib: assert these parameters positive (comma-separated, or `all`).
    #[arg(long, value_delimiter = ',', value_name = "NAMES", conflicts_with_all = ["hopf", "map", "merge"])]
    pub positive: Vec<String>,
    /// Lower end of the --hopf search (default -1e9).
    #[arg(long, allow_hyphen_values = true, requires = "hopf")]
    pub from: Option<f64>,
    /// Upper end of the --hopf search (default 1e9).
    #[arg(long, allow_hyphen_values = true, requires = "hopf")]
    pub to: Option<f64>,
    /// Also integrate just past each supercritical point and compare the limit cycle's amplitude
    /// with the normal form's.
    #[arg(long, requires = "hopf")]
    pub simulate: bool,
    /// A map axis NAME=LO:HI:N (N points, ends included); give it twice.
    #[arg(long, value_name = "NAME=LO:HI:N", requires = "out")]
    pub map: Vec<String>,
    /// A box axis NAME=LO:HI of the Hopf and fold curves and their codimension-2 points;
    /// give it twice.
    #[arg(long, value_name = "NAME=LO:HI", allow_hyphen_values = true,
          conflicts_with_all = ["map", "hopf", "merge", "shard"])]
    pub curve: Vec<String>,
    /// Directory for map.csv and map.svg, or curve.csv, points.json and curve.svg.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Compute only every N-th row of the map, from row I (I/N), into DIR/map.shard-I-of-N.csv.
    #[arg(long, requires = "map")]
    pub shard: Option<String>,
    /// Merge the shards in --out into map.csv and map.svg.
    #[arg(long, requires = "out", conflicts_with_all = ["map", "hopf", "shard"])]
    pub merge: bool,
    /// Term budget per coefficient or minor of the exact analysis.
    #[arg(long, default_value_t = 1_000_000, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_terms: u64,
}

/// Output formats of symbolic reports.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolicFormat {
    /// A readable report.
    Text,
    /// LaTeX `align*` environments.
    Latex,
    /// `{"variables", "charpoly", "hurwitz", "hopf"}`, polynomials in SymPy syntax.
    Json,
    /// Liu's conditions and the stability conditions as an SMT-LIB 2 formula over the reals
    /// (QF_NRA), for z3 or cvc5.
    Smtlib,
}

/// Output formats of the paper report.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReportFormat {
    /// A wrapped text report (the default on a terminal).
    Text,
    /// One Markdown table per section (the default when the output is not a terminal).
    Markdown,
    /// `{"checks": [{"id", "paper", "ours", "rel_diff", "status", "note"}]}`.
    Json,
}

#[derive(Args, Debug)]
pub struct PaperArgs {
    /// Output format [default: text on a terminal, markdown otherwise].
    #[arg(long, value_enum)]
    pub format: Option<ReportFormat>,
}

#[derive(Args, Debug)]
pub struct HurwitzArgs {
    /// Matrix file: one row per line, comma-separated polynomial entries.
    #[arg(required_unless_present = "poly")]
    pub file: Option<PathBuf>,
    /// A characteristic polynomial instead of a matrix, e.g. "lambda^3 + a*lambda^2 + b*lambda + c"
    /// (its leading coefficient must be a number; it is divided by it).
    #[arg(long, conflicts_with = "file", allow_hyphen_values = true)]
    pub poly: Option<String>,
    /// The variable of --poly's polynomial [default: lambda].
    #[arg(long)]
    pub var: Option<String>,
    /// With --format smtlib: assert these variables positive (comma-separated, or `all`).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    pub positive: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: SymbolicFormat,
    /// Algorithm for the Hurwitz minors.
    #[arg(long, value_enum, default_value = "auto")]
    pub algorithm: AlgorithmArg,
    /// Refuse a matrix whose coefficients or minors may have more terms than this (a bound
    /// computed from the entries before any expansion; the default keeps memory to a few GB).
    #[arg(long, default_value_t = 1_000_000, value_parser = clap::value_parser!(u64).range(1..))]
    pub max_terms: u64,
    /// Print a per-stage timing table on stderr.
    #[arg(long)]
    pub time: bool,
}

/// How `derive` computes the minors.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AlgorithmArg {
    /// The faster route for the input, by a cost model (Bareiss for small matrices with few
    /// terms, modular for larger ones with variables).
    Auto,
    /// Multi-modular evaluation-interpolation (for the panel: pi removed by weighted homogeneity).
    Modular,
    /// One fraction-free Bareiss pass over Q[variables] (the simple oracle).
    Bareiss,
}

#[derive(Args, Debug)]
pub struct DeriveArgs {
    /// Number of Galerkin modes N (the Jacobian is 2N x 2N).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=10))]
    pub modes: u32,
    /// Output format.
    #[arg(long, value_enum, default_value = "text")]
    pub format: SymbolicFormat,
    /// Algorithm for the Hurwitz minors.
    #[arg(long, value_enum, default_value = "auto")]
    pub algorithm: AlgorithmArg,
    /// Print a per-stage timing table on stderr.
    #[arg(long)]
    pub time: bool,
}

/// Flutter-point methods.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodArg {
    /// The derived 2-mode formulas, compiled.
    ClosedForm,
    /// The algebraic criterion on compiled Hurwitz minors.
    Hurwitz,
    /// Eigenvalues on a step-1 scan of p1, then bisection.
    Eigen,
    /// Eigenvalues, doubling bracket, Brent's method.
    EigenBrent,
    /// det(2A (.) I), doubling bracket, Brent's method.
    Bialternate,
}

/// Output of a single flutter point.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointFormat {
    /// Readable lines.
    Text,
    /// `{"modes", "p2", "R_T", "p1_cr", "omega", "p1_div", "method"}`.
    Json,
}

#[derive(Args, Debug)]
pub struct FlutterArgs {
    /// Number of Galerkin modes N (with --config: from the file).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=8), conflicts_with = "config")]
    pub modes: u32,
    /// Aerodynamic damping p2 > 0: a number or start:stop:count.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "config",
        conflicts_with = "config"
    )]
    pub p2: Option<String>,
    /// Thermal load R_T (below 17 pi^2/5 for 2 modes): a number or start:stop:count.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "config",
        conflicts_with = "config"
    )]
    pub rt: Option<String>,
    /// A physical panel in TOML (SI units): gives the flutter speed U_cr and more.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// With --config: U = M a_inf, solve for the flutter Mach number (flow.mach is not used).
    #[arg(long, requires = "config")]
    pub matched: bool,
    /// How to find the flutter point.
    #[arg(long, value_enum, default_value = "hurwitz")]
    pub method: MethodArg,
    /// Output format for a single point (ranges always give CSV).
    #[arg(long, value_enum, default_value = "text")]
    pub format: PointFormat,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// The panel in TOML (SI units), as for `flutter --config`.
    #[arg(long, required_unless_present = "merge")]
    pub config: Option<PathBuf>,
    /// The numeric key to vary, e.g. thermal.delta_t, flow.mach, flow.altitude, geometry.thickness.
    #[arg(long, required_unless_present = "merge")]
    pub param: Option<String>,
    /// First value.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "merge")]
    pub from: Option<f64>,
    /// Last value.
    #[arg(long, allow_hyphen_values = true, required_unless_present = "merge")]
    pub to: Option<f64>,
    /// Number of values, ends included.
    #[arg(long, required_unless_present = "merge", value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    pub steps: Option<u32>,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Compute only shard I of N (every N-th step, from step I), e.g. for a Slurm job array.
    #[arg(long, conflicts_with = "merge")]
    pub shard: Option<String>,
    /// U = M a_inf: the flutter Mach number at each step (flow.mach is not used).
    #[arg(long, conflicts_with = "merge")]
    pub matched: bool,
    /// Merge the shards' CSVs in --out into sweep.csv and sweep.svg.
    #[arg(long, conflicts_with_all = ["config", "param", "from", "to", "steps"])]
    pub merge: bool,
}

/// Target languages of code generation.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LanguageArg {
    /// One self-contained Rust file.
    Rust,
    /// C99 with math.h.
    C,
    /// Python 3, standard library only.
    Python,
    /// Julia.
    Julia,
    /// LaTeX align* environment.
    Latex,
}

/// Which formulas to generate.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum WhatArg {
    /// Characteristic polynomial coefficients.
    Charpoly,
    /// Hurwitz minors.
    Hurwitz,
    /// Flutter pressure and frequency (2 modes).
    Flutter,
    /// Everything available.
    All,
}

#[derive(Args, Debug)]
pub struct CodegenArgs {
    /// Target language.
    #[arg(long, value_enum)]
    pub lang: LanguageArg,
    /// Number of Galerkin modes N.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=8), conflicts_with = "model")]
    pub modes: u32,
    /// A model file (TOML) whose coefficients, minors and omega^2 to generate instead of the panel's.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Which formulas.
    #[arg(long, value_enum, default_value = "all")]
    pub what: WhatArg,
}

#[derive(Args, Debug)]
pub struct ConvergeArgs {
    /// Largest number of Galerkin modes M (the study runs N = 1..M).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=8))]
    pub max_modes: u32,
    /// Aerodynamic damping p2 > 0.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub p2: f64,
    /// Thermal load R_T (below 17 pi^2/5 for 2 modes).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub rt: f64,
    /// Directory for converge.csv, converge.svg and stability_map.svg.
    #[arg(long, default_value = "out/converge")]
    pub out: std::path::PathBuf,
}
