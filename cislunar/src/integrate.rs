//! Dormand–Prince 8(5,3) adaptive integrator (DOP853, Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.10)
//! with its 7th-order dense output.
//!
//! Hand-written rather than taken from a crate because the FMUs need: fixed-size `SVector` states with no heap
//! allocation per step, per-component absolute tolerances, a step-size state the caller owns (so an FMU state
//! snapshot restores bit-identical stepping), and a correct dense output (the crates reviewed in docs/dependencies.md
//! §Integrator have dense-output bugs). The coefficients are those of Hairer's `dop853.f`.

// The coefficients are kept to the digits Hairer publishes, beyond f64 precision, so they can be checked.
#![allow(clippy::excessive_precision)]

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Error-control tolerances: a step is accepted when the scaled error, with scale
/// `atol_i + rtol·max(|y_i|, |y_new,i|)`, is ≤ 1 (Hairer's norm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tolerances<const N: usize> {
    pub rtol: f64,
    pub atol: SVector<f64, N>,
}

/// Why a propagation stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError {
    /// The right-hand side or the state became NaN/Inf at time `t`.
    NonFinite { t: f64 },
    /// The step size fell below the round-off limit at time `t`.
    StepTooSmall { t: f64, h: f64 },
    /// More than `max` steps were needed.
    TooManySteps { t: f64, max: usize },
    /// The observer asked to stop (the message says why).
    Stopped { t: f64, reason: String },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NonFinite { t } => write!(f, "state or derivative not finite at t = {t} s"),
            Self::StepTooSmall { t, h } => write!(f, "step size {h:e} s too small at t = {t} s"),
            Self::TooManySteps { t, max } => write!(f, "more than {max} integrator steps (reached t = {t} s)"),
            Self::Stopped { t, reason } => write!(f, "stopped at t = {t} s: {reason}"),
        }
    }
}

impl std::error::Error for IntegrationError {}

/// Counters of one propagation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub evaluations: usize,
}

/// Integrator settings and the step size carried between calls.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Dop853<const N: usize> {
    pub tol: Tolerances<N>,
    /// Step size to try first; 0 means "choose one" (Hairer's initial-step heuristic). Updated on return.
    pub h: f64,
    pub max_steps: usize,
}

/// What an observer returns after each accepted step.
pub enum Control {
    Continue,
    Stop(String),
}

// Dormand–Prince 8(5,3) coefficients (Hairer's dop853.f). Stage i uses A[i][..i]; stage 11 is at c = 1.
const C: [f64; 16] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

const A: [[f64; 15]; 16] = {
    let mut a = [[0.0; 15]; 16];
    a[1][0] = 5.26001519587677318785587544488e-2;
    a[2][0] = 1.97250569845378994544595329183e-2;
    a[2][1] = 5.91751709536136983633785987549e-2;
    a[3][0] = 2.95875854768068491816892993775e-2;
    a[3][2] = 8.87627564304205475450678981324e-2;
    a[4][0] = 2.41365134159266685502369798665e-1;
    a[4][2] = -8.84549479328286085344864962717e-1;
    a[4][3] = 9.24834003261792003115737966543e-1;
    a[5][0] = 3.7037037037037037037037037037e-2;
    a[5][3] = 1.70828608729473871279604482173e-1;
    a[5][4] = 1.25467687566822425016691814123e-1;
    a[6][0] = 3.7109375e-2;
    a[6][3] = 1.70252211019544039314978060272e-1;
    a[6][4] = 6.02165389804559606850219397283e-2;
    a[6][5] = -1.7578125e-2;
    a[7][0] = 3.70920001185047927108779319836e-2;
    a[7][3] = 1.70383925712239993810214054705e-1;
    a[7][4] = 1.07262030446373284651809199168e-1;
    a[7][5] = -1.53194377486244017527936158236e-2;
    a[7][6] = 8.27378916381402288758473766002e-3;
    a[8][0] = 6.24110958716075717114429577812e-1;
    a[8][3] = -3.36089262944694129406857109825;
    a[8][4] = -8.68219346841726006818189891453e-1;
    a[8][5] = 2.75920996994467083049415600797e1;
    a[8][6] = 2.01540675504778934086186788979e1;
    a[8][7] = -4.34898841810699588477366255144e1;
    a[9][0] = 4.77662536438264365890433908527e-1;
    a[9][3] = -2.48811461997166764192642586468;
    a[9][4] = -5.90290826836842996371446475743e-1;
    a[9][5] = 2.12300514481811942347288949897e1;
    a[9][6] = 1.52792336328824235832596922938e1;
    a[9][7] = -3.32882109689848629194453265587e1;
    a[9][8] = -2.03312017085086261358222928593e-2;
    a[10][0] = -9.3714243008598732571704021658e-1;
    a[10][3] = 5.18637242884406370830023853209;
    a[10][4] = 1.09143734899672957818500254654;
    a[10][5] = -8.14978701074692612513997267357;
    a[10][6] = -1.85200656599969598641566180701e1;
    a[10][7] = 2.27394870993505042818970056734e1;
    a[10][8] = 2.49360555267965238987089396762;
    a[10][9] = -3.0467644718982195003823669022;
    a[11][0] = 2.27331014751653820792359768449;
    a[11][3] = -1.05344954667372501984066689879e1;
    a[11][4] = -2.00087205822486249909675718444;
    a[11][5] = -1.79589318631187989172765950534e1;
    a[11][6] = 2.79488845294199600508499808837e1;
    a[11][7] = -2.85899827713502369474065508674;
    a[11][8] = -8.87285693353062954433549289258;
    a[11][9] = 1.23605671757943030647266201528e1;
    a[11][10] = 6.43392746015763530355970484046e-1;
    // Dense-output stages 13..15 (index 12 is f(t+h, y_new)).
    a[13][0] = 5.61675022830479523392909219681e-2;
    a[13][6] = 2.53500210216624811088794765333e-1;
    a[13][7] = -2.46239037470802489917441475441e-1;
    a[13][8] = -1.24191423263816360469010140626e-1;
    a[13][9] = 1.5329179827876569731206322685e-1;
    a[13][10] = 8.20105229563468988491666602057e-3;
    a[13][11] = 7.56789766054569976138603589584e-3;
    a[13][12] = -8.298e-3;
    a[14][0] = 3.18346481635021405060768473261e-2;
    a[14][5] = 2.83009096723667755288322961402e-2;
    a[14][6] = 5.35419883074385676223797384372e-2;
    a[14][7] = -5.49237485713909884646569340306e-2;
    a[14][10] = -1.08347328697249322858509316994e-4;
    a[14][11] = 3.82571090835658412954920192323e-4;
    a[14][12] = -3.40465008687404560802977114492e-4;
    a[14][13] = 1.41312443674632500278074618366e-1;
    a[15][0] = -4.28896301583791923408573538692e-1;
    a[15][5] = -4.69762141536116384314449447206;
    a[15][6] = 7.68342119606259904184240953878;
    a[15][7] = 4.06898981839711007970213554331;
    a[15][8] = 3.56727187455281109270669543021e-1;
    a[15][12] = -1.39902416515901462129418009734e-3;
    a[15][13] = 2.9475147891527723389556272149;
    a[15][14] = -9.15095847217987001081870187138;
    a
};

/// 8th-order weights on stages 0..11.
const B: [f64; 12] = [
    5.42937341165687622380535766363e-2,
    0.0,
    0.0,
    0.0,
    0.0,
    4.45031289275240888144113950566,
    1.89151789931450038304281599044,
    -5.8012039600105847814672114227,
    3.1116436695781989440891606237e-1,
    -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1,
    4.47106157277725905176885569043e-2,
];
/// 5th-order error weights on stages 0..11 (Hairer's er1, er6..er12).
const ER: [f64; 12] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];
/// 3rd-order error weights (bhh1, bhh2, bhh3) on stages 0, 8, 11.
const BHH: [f64; 3] =
    [0.244094488188976377952755905512, 0.733846688281611857341361741547, 0.220588235294117647058823529412e-1];

/// Dense-output weights d4..d7 on stages 0..15 (Hairer's d41..d716).
const D: [[f64; 16]; 4] = {
    let mut d = [[0.0; 16]; 4];
    d[0] = [
        -0.84289382761090128651353491142e1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e1,
        0.23846676565120698287728149680e1,
        0.21170345824450282767155149946e1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e2,
        -0.91946323924783554000451984436e1,
        -0.44360363875948939664310572000e1,
    ];
    d[1] = [
        0.10427508642579134603413151009e2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e3,
        0.16520045171727028198505394887e3,
        -0.37454675472269020279518312152e3,
        -0.22113666853125306036270938578e2,
        0.77334326684722638389603898808e1,
        -0.30674084731089398182061213626e2,
        -0.93321305264302278729567221706e1,
        0.15697238121770843886131091075e2,
        -0.31139403219565177677282850411e2,
        -0.93529243588444783865713862664e1,
        0.35816841486394083752465898540e2,
    ];
    d[2] = [
        0.19985053242002433820987653617e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e3,
        -0.18917813819516756882830838328e3,
        0.52780815920542364900561016686e3,
        -0.11573902539959630126141871134e2,
        0.68812326946963000169666922661e1,
        -0.10006050966910838403183860980e1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e1,
        -0.60196695231264120758267380846e2,
        0.84320405506677161018159903784e2,
        0.11992291136182789328035130030e2,
    ];
    d[3] = [
        -0.25693933462703749003312586129e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e3,
        -0.23152937917604549567536039109e3,
        0.35763911791061412378285349910e3,
        0.93405324183624310003907691704e2,
        -0.37458323136451633156875139351e2,
        0.10409964950896230045147246184e3,
        0.29840293426660503123344363579e2,
        -0.43533456590011143754432175058e2,
        0.96324553959188282948394950600e2,
        -0.39177261675615439165231486172e2,
        -0.14972683625798562581422125276e3,
    ];
    d
};

/// The 7th-order continuous extension over one accepted step [t0, t0 + h].
#[derive(Debug, Clone)]
pub struct Dense<const N: usize> {
    t0: f64,
    h: f64,
    r: [SVector<f64, N>; 8],
}

impl<const N: usize> Dense<N> {
    /// State at `t` (meant for t in [t0, t0 + h]).
    pub fn eval(&self, t: f64) -> SVector<f64, N> {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let r = &self.r;
        let conpar = r[4] + (r[5] + (r[6] + r[7] * s) * s1) * s;
        r[0] + (r[1] + (r[2] + (r[3] + conpar * s1) * s) * s1) * s
    }
}

/// One accepted step, as handed to an observer.
pub struct StepView<'a, const N: usize, F> {
    pub t0: f64,
    pub y0: SVector<f64, N>,
    pub t1: f64,
    pub y1: SVector<f64, N>,
    k: &'a [SVector<f64, N>; 16],
    f: &'a F,
}

impl<const N: usize, F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>> StepView<'_, N, F> {
    /// Builds the dense output of this step (three extra right-hand-side evaluations).
    pub fn dense(&self) -> Dense<N> {
        let h = self.t1 - self.t0;
        let mut k = *self.k;
        for i in 13..16 {
            let mut y = self.y0;
            for (j, kj) in k.iter().enumerate().take(i) {
                if A[i][j] != 0.0 {
                    y += kj * (h * A[i][j]);
                }
            }
            k[i] = (self.f)(self.t0 + C[i] * h, &y);
        }
        let ydiff = self.y1 - self.y0;
        let bspl = k[0] * h - ydiff;
        let mut r = [SVector::<f64, N>::zeros(); 8];
        r[0] = self.y0;
        r[1] = ydiff;
        r[2] = bspl;
        r[3] = ydiff - k[12] * h - bspl;
        for (m, dm) in D.iter().enumerate() {
            let mut acc = SVector::<f64, N>::zeros();
            for (j, kj) in k.iter().enumerate() {
                if dm[j] != 0.0 {
                    acc += kj * dm[j];
                }
            }
            r[4 + m] = acc * h;
        }
        Dense { t0: self.t0, h, r }
    }
}

impl<const N: usize> Dop853<N> {
    pub fn new(tol: Tolerances<N>) -> Self {
        Self { tol, h: 0.0, max_steps: 1_000_000 }
    }

    /// Integrates `y' = f(t, y)` from `(t0, y0)` to exactly `t1` (either direction).
    pub fn propagate<F>(
        &mut self,
        f: &F,
        t0: f64,
        y0: SVector<f64, N>,
        t1: f64,
    ) -> Result<(SVector<f64, N>, Stats), IntegrationError>
    where
        F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        self.propagate_observed(f, t0, y0, t1, |_| Control::Continue)
    }

    /// As [`Self::propagate`], calling `observe` after every accepted step (e.g. for event location with
    /// [`StepView::dense`]). `Control::Stop` ends the propagation with [`IntegrationError::Stopped`].
    pub fn propagate_observed<F, O>(
        &mut self,
        f: &F,
        t0: f64,
        y0: SVector<f64, N>,
        t1: f64,
        mut observe: O,
    ) -> Result<(SVector<f64, N>, Stats), IntegrationError>
    where
        F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
        O: FnMut(&StepView<'_, N, F>) -> Control,
    {
        let mut stats = Stats::default();
        let span = t1 - t0;
        if span == 0.0 {
            return Ok((y0, stats));
        }
        let dir = span.signum();
        let mut t = t0;
        let mut y = y0;
        let mut k = [SVector::<f64, N>::zeros(); 16];
        k[0] = f(t, &y);
        stats.evaluations += 1;
        if !finite(&y) || !finite(&k[0]) {
            return Err(IntegrationError::NonFinite { t });
        }
        let mut h = if self.h != 0.0 && self.h.is_finite() {
            self.h.abs()
        } else {
            self.initial_step(f, t, &y, &k[0], dir, span.abs(), &mut stats)
        };
        let mut last_rejected = false;
        loop {
            let remaining = (t1 - t) * dir;
            let last = h >= remaining * (1.0 - 1e-14);
            let hs = if last { remaining } else { h };
            if hs <= f64::EPSILON * 16.0 * t.abs().max(1.0) {
                return Err(IntegrationError::StepTooSmall { t, h: hs });
            }
            if stats.accepted + stats.rejected >= self.max_steps {
                return Err(IntegrationError::TooManySteps { t, max: self.max_steps });
            }
            let hd = hs * dir;
            for i in 1..12 {
                let mut yi = y;
                for (j, kj) in k.iter().enumerate().take(i) {
                    if A[i][j] != 0.0 {
                        yi += kj * (hd * A[i][j]);
                    }
                }
                k[i] = f(t + C[i] * hd, &yi);
            }
            stats.evaluations += 11;
            let mut incr = SVector::<f64, N>::zeros();
            let mut e5 = SVector::<f64, N>::zeros();
            for j in 0..12 {
                if B[j] != 0.0 {
                    incr += k[j] * B[j];
                }
                if ER[j] != 0.0 {
                    e5 += k[j] * ER[j];
                }
            }
            let e3 = incr - k[0] * BHH[0] - k[8] * BHH[1] - k[11] * BHH[2];
            let y_new = y + incr * hd;
            let (mut err5, mut err3) = (0.0, 0.0);
            for i in 0..N {
                let sk = self.tol.atol[i] + self.tol.rtol * y[i].abs().max(y_new[i].abs());
                err5 += (e5[i] / sk).powi(2);
                err3 += (e3[i] / sk).powi(2);
            }
            let mut deno = err5 + 0.01 * err3;
            if deno <= 0.0 {
                deno = 1.0;
            }
            let err = hs * err5 * (1.0 / (N as f64 * deno)).sqrt();
            if !err.is_finite() || !finite(&y_new) {
                // Treat as a failed step: shrink hard, give up if that stops helping.
                stats.rejected += 1;
                h = hs * 0.1;
                last_rejected = true;
                if h <= f64::EPSILON * 16.0 * t.abs().max(1.0) {
                    return Err(IntegrationError::NonFinite { t });
                }
                continue;
            }
            let fac11 = err.powf(0.125);
            let fac = (fac11 / 0.9).clamp(1.0 / 6.0, 1.0 / 0.333);
            let mut h_new = hs / fac;
            if err <= 1.0 {
                stats.accepted += 1;
                k[12] = f(t + hd, &y_new);
                stats.evaluations += 1;
                if !finite(&k[12]) {
                    return Err(IntegrationError::NonFinite { t: t + hd });
                }
                if last_rejected {
                    h_new = h_new.min(hs);
                }
                last_rejected = false;
                let t_new = if last { t1 } else { t + hd };
                let view = StepView { t0: t, y0: y, t1: t_new, y1: y_new, k: &k, f };
                let control = observe(&view);
                t = t_new;
                y = y_new;
                k[0] = k[12];
                if !last {
                    h = h_new;
                }
                if let Control::Stop(reason) = control {
                    self.h = h;
                    return Err(IntegrationError::Stopped { t, reason });
                }
                if last {
                    // Keep the controller's suggestion unless the final step was a short remainder.
                    self.h = if hs < h { h } else { h_new };
                    return Ok((y, stats));
                }
            } else {
                stats.rejected += 1;
                last_rejected = true;
                h = hs / (1.0 / 0.333f64).min(fac11 / 0.9);
            }
        }
    }

    /// Hairer's initial step-size heuristic (dop853.f `hinit`, order 8).
    #[allow(clippy::too_many_arguments)] // the argument list of dop853.f's HINIT, kept so the port reads against it
    fn initial_step<F>(
        &self,
        f: &F,
        t: f64,
        y: &SVector<f64, N>,
        f0: &SVector<f64, N>,
        dir: f64,
        hmax: f64,
        stats: &mut Stats,
    ) -> f64
    where
        F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        let sk = |i: usize| self.tol.atol[i] + self.tol.rtol * y[i].abs();
        let (mut dnf, mut dny) = (0.0, 0.0);
        for i in 0..N {
            dnf += (f0[i] / sk(i)).powi(2);
            dny += (y[i] / sk(i)).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 { 1e-6 } else { (dny / dnf).sqrt() * 0.01 };
        h = h.min(hmax);
        let y1 = y + f0 * (h * dir);
        let f1 = f(t + h * dir, &y1);
        stats.evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..N {
            der2 += ((f1[i] - f0[i]) / sk(i)).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 { (h * 1e-3).max(1e-6) } else { (0.01 / der12).powf(1.0 / 8.0) };
        (100.0 * h).min(h1).min(hmax)
    }
}

fn finite<const N: usize>(v: &SVector<f64, N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector4;

    /// Planar Kepler orbit, μ = 1, state [x, y, vx, vy].
    fn kepler(_t: f64, s: &Vector4<f64>) -> Vector4<f64> {
        let r3 = (s[0] * s[0] + s[1] * s[1]).powf(1.5);
        Vector4::new(s[2], s[3], -s[0] / r3, -s[1] / r3)
    }

    /// Exact Kepler solution for e, started at periapsis, a = 1.
    fn kepler_exact(e: f64, t: f64) -> Vector4<f64> {
        let m = t; // mean motion 1
        let mut ea = m;
        for _ in 0..50 {
            ea -= (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
        }
        let (s, c) = ea.sin_cos();
        let b = (1.0 - e * e).sqrt();
        let edot = 1.0 / (1.0 - e * c);
        Vector4::new(c - e, b * s, -s * edot, b * c * edot)
    }

    fn solver(tol: f64) -> Dop853<4> {
        Dop853::new(Tolerances { rtol: tol, atol: Vector4::repeat(tol) })
    }

    #[test]
    fn kepler_endpoint_matches_exact_solution() {
        let e = 0.5;
        let y0 = kepler_exact(e, 0.0);
        let t1 = 2.0 * std::f64::consts::PI * 3.0;
        let (y, stats) = solver(1e-12).propagate(&kepler, 0.0, y0, t1).unwrap();
        let err = (y - kepler_exact(e, t1)).amax();
        assert!(err < 1e-9, "endpoint error {err:e} ({stats:?})");
        assert!(stats.accepted > 50);
    }

    #[test]
    fn backward_integration_returns_to_start() {
        let y0 = kepler_exact(0.5, 0.0);
        let mut s = solver(1e-13);
        let (y1, _) = s.propagate(&kepler, 0.0, y0, 5.0).unwrap();
        s.h = 0.0;
        let (y2, _) = s.propagate(&kepler, 5.0, y1, 0.0).unwrap();
        assert!((y2 - y0).amax() < 1e-10, "{:e}", (y2 - y0).amax());
    }

    /// Regression test for the dense-output bug class noted in docs/dependencies.md §Integrator: the interpolant
    /// inside each step must be as accurate as the step points (1e-7 there vs 4e-11 in the buggy crate).
    #[test]
    fn dense_output_is_as_accurate_as_step_points() {
        let e = 0.5;
        let y0 = kepler_exact(e, 0.0);
        let t1 = 2.0 * std::f64::consts::PI;
        let mut worst_dense: f64 = 0.0;
        let mut worst_node: f64 = 0.0;
        let (_, _) = solver(1e-12)
            .propagate_observed(&kepler, 0.0, y0, t1, |step| {
                let d = step.dense();
                worst_node = worst_node.max((step.y1 - kepler_exact(e, step.t1)).amax());
                for i in 1..10 {
                    let t = step.t0 + (step.t1 - step.t0) * i as f64 / 10.0;
                    worst_dense = worst_dense.max((d.eval(t) - kepler_exact(e, t)).amax());
                }
                assert!((d.eval(step.t1) - step.y1).amax() < 1e-14);
                Control::Continue
            })
            .unwrap();
        assert!(worst_node < 1e-9, "node error {worst_node:e}");
        assert!(worst_dense < 3.0 * worst_node.max(1e-11), "dense {worst_dense:e} vs nodes {worst_node:e}");
    }

    #[test]
    fn carried_step_size_gives_identical_restart() {
        let y0 = kepler_exact(0.3, 0.0);
        let mut a = solver(1e-12);
        let (ya, _) = a.propagate(&kepler, 0.0, y0, 1.0).unwrap();
        let mut b = a;
        let (yb1, _) = a.propagate(&kepler, 1.0, ya, 2.0).unwrap();
        let (yb2, _) = b.propagate(&kepler, 1.0, ya, 2.0).unwrap();
        assert_eq!(yb1, yb2);
    }

    #[test]
    fn non_finite_derivative_is_reported() {
        let f = |t: f64, y: &Vector4<f64>| if t > 0.5 { Vector4::repeat(f64::NAN) } else { *y };
        let r = solver(1e-10).propagate(&f, 0.0, Vector4::repeat(1.0), 1.0);
        assert!(
            matches!(r, Err(IntegrationError::NonFinite { .. }) | Err(IntegrationError::StepTooSmall { .. })),
            "{r:?}"
        );
    }
}
