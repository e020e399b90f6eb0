//! `documentation/index.html` of each model's FMU (either version): the model's own page
//! text around the rows generated from its variable table.

use compressor_suspension::export::{Entry, ValueType, Version};

use crate::MasterError;

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn variable_rows(model: &Entry) -> String {
    let mut rows = String::new();
    for (vr, v) in (model.variables)().iter().enumerate() {
        let kind = match v.value_type {
            ValueType::Real => "Real".to_string(),
            ValueType::Integer => "Integer".to_string(),
            ValueType::Boolean => "Boolean".to_string(),
            ValueType::Enumeration(e) => format!("{} ({})", e.type_name, e.listing()),
        };
        let start = v.start.map_or(String::new(), |s| format!("{s}"));
        let range = v
            .range
            .map_or(String::new(), |(lo, hi)| format!("{lo} to {hi}"));
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            escape(&kind),
            start,
            escape(v.unit),
            range,
            escape(v.description)
        );
    }
    rows
}

/// The page of `model`.
pub fn index_html(model: &Entry, version: Version) -> Result<String, MasterError> {
    let page = match model.identifier {
        "CompressorSuspension" => compressor_suspension(model),
        "CompressorShell" => compressor_shell(model),
        "CompressorInShell" => compressor_in_shell(model),
        "CompressorDrive" => compressor_drive(model),
        other => {
            return Err(MasterError::Experiment(format!(
                "no documentation page is written for model {other}"
            )))
        }
    };
    Ok(page.replacen(VERSION_MARK, &version_note(model, version), 1))
}

/// Where [`page`] puts the line that names the FMI version.
const VERSION_MARK: &str = "<!-- version -->";

/// The page's line on the FMI version of the archive it is in.
fn version_note(model: &Entry, version: Version) -> String {
    match version {
        Version::Fmi2 => format!(
            "<p>FMI 2.0 FMU (Model Exchange and Co-Simulation), GUID <code>{}</code>.</p>",
            model.guid
        ),
        Version::Fmi3 => format!(
            "<p>FMI 3.0 FMU (Model Exchange and Co-Simulation), instantiation token \
             <code>{}</code>: the same variables, value references and results as the \
             model's FMI 2.0 FMU, with FMI 3.0's functions (<code>fmi3...</code>). FMI 3.0 \
             has no input derivatives: in Co-Simulation an input holds over a step. The \
             mechanical ports are terminals (<code>terminalsAndIcons/terminalsAndIcons.xml</code>).</p>",
            model.instantiation_token
        ),
    }
}

/// The page around `body`: title, the GUID, the body's sections, then the
/// variable table.
fn page(model: &Entry, title: &str, body: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id} FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head>
<body>
<h1>{id}: {title}</h1>
{mark}
{body}
<h2>Variables</h2>
<table>
<tr><th>name</th><th>vr</th><th>causality</th><th>variability</th><th>type</th><th>start</th><th>unit</th><th>range</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        id = model.identifier,
        mark = VERSION_MARK,
        rows = variable_rows(model)
    )
}

/// How every model of the library steps.
const NUMERICS: &str = r#"<h2>Numerics</h2>
<p>The state is advanced with the exact transition matrix <code>exp(A h)</code> of the linear system. At constant
speed the step is exact for any step size (the periodic solution is known in closed form). While the speed
changes (input derivative set with <code>fmi2SetRealInputDerivatives</code>, order 1), the forcing is integrated
with 5-point Gauss-Legendre quadrature on substeps short enough for a relative error below 4e-13 per substep.
An input given with its first derivative ramps linearly over the next step, and its response is exact; without
a derivative it holds over the step. After the step an input reads the ramp's end value until it is set again.
The tolerance of <code>fmi2SetupExperiment</code> is not needed and not used. Running RMS values are time averages
of the squared output since <code>rms.startTime</code>, integrated exactly over each step.</p>"#;

fn compressor_suspension(model: &Entry) -> String {
    let intro = r#"<p>The compressor block is a 6-DoF rigid body on four
vertical helical springs inside a shell, shaken by the piston's inertia force and the crank's
rotating unbalance at the force point 51 mm above the centre of gravity. Outputs are the accelerations at a
sensor point, the body motion, the load on the shell through the springs and running RMS values. The shell's
motion at the base centre B (<code>shell.x</code> to <code>shell.omegaZ</code>) is an input, zero by default (a rigid
shell): connect it to the outputs of the same names of CompressorShell, and <code>base.*</code> to its
<code>load.*</code>. The accelerations and <code>base.*</code> depend on the shell inputs directly (declared in
<code>ModelStructure</code>), so a master steps the shell first.</p>
"#;
    page(
        model,
        "a hermetic compressor on four helical springs",
        &[
            intro,
            COMPRESSOR_BODY,
            NUMERICS,
            &fmpy_example(
                model.identifier,
                "{'spring.d': 1.8e-3, 'spring.mode': 1, 'spring.material': 4}",
                "'sensor.ax', 'sensor.ay', 'sensor.az', 'rms.objective', 'base.Fx'",
                "rms.objective",
            ),
        ]
        .concat(),
    )
}

fn compressor_shell(model: &Entry) -> String {
    let body = r#"<p>The compressor's shell is a 6-DoF rigid body on four rubber
grommets to the cabinet, driven by the force and moment at the base centre B that the compressor's springs
put on it (<code>load.Fx</code> to <code>load.Mz</code>: connect the compressor FMU's <code>base.*</code>). Outputs
are the shell motion at B (<code>shell.x</code> to <code>shell.omegaZ</code>: connect them to the compressor FMU's
inputs of the same names), the acceleration at a shell sensor point, and the force and moment into the cabinet
with their running RMS values. The motion and the cabinet load are states (no direct dependency on
<code>load.*</code>); the shell sensor acceleration depends on the load directly. The shell starts at rest in
static equilibrium.</p>
<h2>Equations</h2>
<p><code>M_s q_s'' + C_g q_s' + K_g q_s = f_B</code> with <code>q_s = [X_s, Y_s, Z_s, phi_s, theta_s, psi_s]</code> at B.</p>
<ul>
<li><code>M_s = m_s T(c_s)^T T(c_s) + [0, 0; 0, J_s]</code>: shell mass <code>shell.mass</code>, CG <code>c_s</code>
(<code>shell.cgX/Y/Z</code>) relative to B, inertia tensor <code>J_s</code> about its CG.</li>
<li>Grommets at <code>(+-grommet.x, +-grommet.y, grommet.z)</code> from B, each <code>diag(k_gx, k_gy, k_gz)</code>:
<code>K_g = sum T(g_j)^T k_g T(g_j)</code>; damping <code>C_g = beta_g K_g</code>.</li>
<li>Shell sensor: <code>a_S = T(r_S) q_s''</code>; cabinet load <code>f_cab = K_g q_s + C_g q_s'</code>;
<code>rms.cabinet.F = sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)</code>.</li>
</ul>
<h2>Assumptions</h2>
<p>Every shell and grommet default (mass 3.2 kg, CG 60 mm above B, inertias, grommets at (+-75, +-65, -30) mm,
rates 0.8e5/0.8e5/1.5e5 N/m, beta_g 0.5 ms, shell sensor at (90, 0, 100) mm) is an assumption, not a measured
value; each is a parameter with a range.</p>
"#;
    page(
        model,
        "the compressor shell on four grommets",
        &[
            body,
            NUMERICS,
            &fmpy_example(
                model.identifier,
                "{'load.Fz': -10.0, 'grommet.kz': 1.2e5}",
                "'shell.z', 'cabinet.Fz', 'rms.cabinet.F'",
                "cabinet.Fz",
            ),
        ]
        .concat(),
    )
}

fn compressor_in_shell(model: &Entry) -> String {
    let intro = r#"<p>The compressor block on its four springs inside its shell on four
rubber grommets to the cabinet: the coupled 12-DoF system <code>M_c x'' + C_c x' + K_c x = F_map F</code> with
<code>x = [q; q_s]</code>, solved exactly in one FMU for users who want one block in a system model. Crank speed in;
out: the compressor's outputs (with <code>base.*</code> the spring load on the moving shell), the shell motion at
B, the shell sensor acceleration, and the force and moment into the cabinet with their running RMS values.
<code>derived.mode.f1</code> to <code>f12</code> are the coupled system's natural frequencies. Start at rest or on
the coupled periodic steady state of the start speed (<code>start.mode</code>).</p>
<h2>Coupling</h2>
<p>The springs connect the compressor's spring tops <code>r_i</code> to the shell points <code>rho_i</code>
(relative to B): their deflections are <code>T(r_i) q - T(rho_i) q_s</code>. The shell obeys
<code>M_s q_s'' + C_g q_s' + K_g q_s = f_B</code> (see CompressorShell).</p>
"#;
    page(
        model,
        "the compressor in its shell on grommets, coupled exactly",
        &[
            intro,
            COMPRESSOR_BODY,
            NUMERICS,
            &fmpy_example(
                model.identifier,
                "{'start.mode': 2, 'grommet.kz': 1.2e5}",
                "'sensor.ax', 'shellSensor.ax', 'cabinet.Fx', 'rms.cabinet.F'",
                "rms.cabinet.F",
            ),
        ]
        .concat(),
    )
}

fn compressor_drive(model: &Entry) -> String {
    let body = r#"<p>The compressor's drive: the thermostat switches the motor on and
off, and the crank speed follows. Connect <code>crank.speed</code> to the compressor FMU's input of the same name.
The output has its first time derivative (<code>fmi2GetRealOutputDerivatives</code>, order 1;
<code>maxOutputDerivativeOrder = 1</code>), so a master that extrapolates inputs can pass it on with
<code>fmi2SetRealInputDerivatives</code>. No inputs and no state: the speed is a closed form of the time since the
start, the same for any communication step.</p>
<h2>Speed history</h2>
<p>Cycle <code>k = 0 .. drive.cycles - 1</code> starts at <code>k P</code>, <code>P = T_on + T_off</code>. With
<code>u</code> the time since the cycle's start, <code>f_n</code> = <code>drive.nominalSpeed</code>,
<code>T_r</code> = <code>drive.rampTime</code>, <code>tau</code> = <code>drive.coastTimeConstant</code>:</p>
<ul>
<li>start ramp, <code>u &lt; min(T_r, T_on)</code>: <code>f = f_k + (f_n - f_k) u / T_r</code>;</li>
<li>running, <code>T_r &lt;= u &lt; T_on</code>: <code>f = f_n</code>;</li>
<li>coast-down after switch-off, <code>u &gt;= T_on</code>: <code>f = f_off exp(-(u - T_on) / tau)</code> with
<code>f_off</code> the speed at switch-off. The crank passes back through the suspension's resonances: the
stop knock. After the last cycle the coast-down goes on.</li>
</ul>
<p><code>f_k</code> is what is left of the previous coast-down (0 for the first cycle), so the speed is continuous.
Its rate <code>crank.speedRate</code> is right-continuous at the switches: the rate of the phase that begins there.</p>
<h2>Assumptions</h2>
<p>The paper runs at a constant 50 Hz. The linear start ramp (0.2 s), the exponential coast-down (0.1 s) and the
shortened on and off times (6 s, 3 s; real ones are minutes, but after 6 s the slowest start transient, the
4.3 Hz mode, is down to about 4 %) are assumptions, each a parameter with a range.</p>
"#;
    page(
        model,
        "the thermostat cycle as crank speed",
        &[
            body,
            &fmpy_example(
                model.identifier,
                "{'drive.rampTime': 0.5}",
                "'crank.speed', 'crank.speedRate'",
                "crank.speed",
            ),
        ]
        .concat(),
    )
}

const COMPRESSOR_BODY: &str = r#"
<h2>Equations</h2>
<p><code>M q'' + C q' + K q = T(r_F)^T F(angle, w, alpha)</code> with <code>q = [X, Y, Z, phi, theta, psi]</code>.</p>
<ul>
<li>Springs at (+a or -b, +-L, -d), each <code>diag(k', k', K)</code>; <code>K = sum T(r_i)^T k_i T(r_i)</code>,
<code>T(r) = [I | -[r]x]</code>.</li>
<li>Design mode: <code>K = G d^4 / (8 D^3 Na)</code>; squared ends, solid length <code>d (Na + 3)</code>; working load m g;
loaded length <code>h_s = L_s + xi m g / K</code>; lateral rate <code>k' = K / (C1 (0.204 (h_s/D)^2 + 0.265))</code>.</li>
<li>Forces: <code>F_x = -m_p x_p'' - m_u e (w^2 cos + alpha sin)</code>, <code>F_y = -m_u e (w^2 sin - alpha cos)</code>,
<code>x_p'' = -r w^2 (cos + lambda cos 2) - r alpha (sin + lambda/2 sin 2)</code>.</li>
<li>Damping: none, mount dampers <code>c = beta k</code>, or Rayleigh <code>alpha M + beta K</code>.</li>
<li>Sensor: <code>a_P = T(r_P) q''</code>; objective (the paper's Eq. 17) <code>sqrt(rms.x^2 + rms.y^2 + rms.z^2)</code>.</li>
</ul>
<h2>Assumptions (defaults: the paper's Table 3 with the assumptions of its reproduction)</h2>
<ul>
<li>Inertias read as kg cm^2 (the paper prints kg mm^2, which is physically impossible).</li>
<li>CG height above the spring tops 57.61 mm (fitted to the first X-theta mode 4.301 Hz).</li>
<li>Crank radius 10 mm, rod 40 mm, reciprocating mass 22.58 g, unbalance 154 g mm, sensor at
(32.36, 32.36, 100) mm: fitted to the paper's Table 6.</li>
<li>Mount dampers with beta = 1.5 ms (the paper has no damping).</li>
<li>Arrangements 1-3 are assumptions; only No. 4 is the paper's.</li>
</ul>
"#;

/// An FMPy example for the page of `identifier`: a run with `start_values`
/// (a Python dict) printing the last value of `printed` among `outputs`.
fn fmpy_example(identifier: &str, start_values: &str, outputs: &str, printed: &str) -> String {
    format!(
        r#"<h2>Using it from FMPy</h2>
<pre>
from fmpy import simulate_fmu
result = simulate_fmu('{identifier}.fmu', stop_time=1.0, output_interval=1e-3,
                      start_values={start_values},
                      output=[{outputs}])
print(result['{printed}'][-1])
</pre>
"#
    )
}
