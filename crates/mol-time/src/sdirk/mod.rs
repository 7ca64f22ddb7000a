//! Singly diagonally implicit Runge–Kutta methods driven by tableaus as data.
