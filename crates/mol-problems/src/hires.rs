//! HIRES (Schäfer 1975; Hairer & Wanner, *Solving ODEs II*, §IV.10), the growth and
//! differentiation of plant tissue, as in the Test Set for IVP Solvers (problem HIRES):
//! eight reactions, `y(0) = (1, 0, 0, 0, 0, 0, 0, 0.0057)`, integrated to `t = 321.8122`.
//! Reference values from the Test Set (RADAU5 in quadruple precision).

use crate::ReferenceProblem;
use mol_core::{Matrix, OdeSystem, StateRefused};

/// The HIRES problem.
#[derive(Debug, Clone, Copy, Default)]
pub struct Hires;

impl OdeSystem for Hires {
    fn dim(&self) -> usize {
        8
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = -1.71 * y[0] + 0.43 * y[1] + 8.32 * y[2] + 0.0007;
        f[1] = 1.71 * y[0] - 8.75 * y[1];
        f[2] = -10.03 * y[2] + 0.43 * y[3] + 0.035 * y[4];
        f[3] = 8.32 * y[1] + 1.71 * y[2] - 1.12 * y[3];
        f[4] = -1.745 * y[4] + 0.43 * y[5] + 0.43 * y[6];
        f[5] = -280.0 * y[5] * y[7] + 0.69 * y[3] + 1.71 * y[4] - 0.43 * y[5] + 0.69 * y[6];
        f[6] = 280.0 * y[5] * y[7] - 1.81 * y[6];
        f[7] = -f[6];
        Ok(())
    }
    fn jacobian(&self, _t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let entries = [
            (0, 0, -1.71),
            (0, 1, 0.43),
            (0, 2, 8.32),
            (1, 0, 1.71),
            (1, 1, -8.75),
            (2, 2, -10.03),
            (2, 3, 0.43),
            (2, 4, 0.035),
            (3, 1, 8.32),
            (3, 2, 1.71),
            (3, 3, -1.12),
            (4, 4, -1.745),
            (4, 5, 0.43),
            (4, 6, 0.43),
            (5, 3, 0.69),
            (5, 4, 1.71),
            (5, 5, -280.0 * y[7] - 0.43),
            (5, 6, 0.69),
            (5, 7, -280.0 * y[5]),
            (6, 5, 280.0 * y[7]),
            (6, 6, -1.81),
            (6, 7, 280.0 * y[5]),
            (7, 5, -280.0 * y[7]),
            (7, 6, 1.81),
            (7, 7, -280.0 * y[5]),
        ];
        for (r, c, v) in entries {
            // Dense storage (the default structure): every entry is in range.
            let _ = jac.set(r, c, v);
        }
        Some(Ok(()))
    }
}

impl ReferenceProblem for Hires {
    fn t_end(&self) -> f64 {
        321.8122
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0057]
    }
    fn reference(&self) -> Vec<f64> {
        vec![
            0.737_131_257_332_566_8e-3,
            0.144_248_572_631_618_5e-3,
            0.588_872_974_096_757_5e-4,
            0.117_565_134_328_314_9e-2,
            0.238_635_619_883_133_1e-2,
            0.623_896_825_274_279_6e-2,
            0.284_999_839_518_576_9e-2,
            0.285_000_160_481_423_1e-2,
        ]
    }
}
