//! The step loop allocates nothing after its first steps.
//!
//! A counting global allocator (per thread, so that the test harness's other threads do not
//! interfere) counts `alloc`/`realloc` calls while the figure-2 model (φ0 = 0.75, A = 0.2,
//! T = 0.3π, Hencky / Kozeny–Carman, Eulerian form) is stepped by BDF, Radau IIA and the default
//! SDIRK on finite volumes (N = 100) and Chebyshev collocation (degree 32). The first step
//! may allocate (the start: initial derivative, initial step size); the next `COUNTED` steps,
//! which cross BDF's order rises from 1 to 5, step-size changes, Jacobian refreshes and
//! refactorisations (the factorisation counter is asserted to have moved, so the window is
//! not trivially idle), must allocate nothing.

use mol_time::{Method, Options, Stepper};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::{Parameters, StandardConstitutive};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn bump() {
    // `try_with`: the slot may be gone while the thread is being torn down.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is a
// thread-local `Cell` with a const initialiser, which itself never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc(layout)
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        bump();
        System.alloc_zeroed(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        bump();
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Steps that may allocate: the start.
const WARM_UP: usize = 1;
/// Steps that must not allocate.
const COUNTED: usize = 200;

/// Allocations during `COUNTED` steps after `WARM_UP` steps, and the number of Jacobians and
/// LU factorisations within the counted window.
fn count(grid: Grid, method: &str) -> (usize, usize, usize) {
    let p = Parameters::figure2();
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", p.phi0()).unwrap();
    let model = Model::new(constitutive, p.loading(), Formulation::Eulerian, &grid).unwrap();
    let options = model.options(&Options::with_tolerances(1e-8, 1e-10));
    let sys = model.system();
    let mut stepper = Method::from_name(method)
        .unwrap()
        .build(sys, 0.0, model.initial_state(), &options)
        .unwrap();
    // Far beyond the window, so that no step is clipped to a stop time inside it.
    let t_stop = 1000.0 * p.period();
    for _ in 0..WARM_UP {
        stepper.step(sys, t_stop).unwrap();
    }
    let before = *stepper.stats();
    let start = allocations();
    for _ in 0..COUNTED {
        stepper.step(sys, t_stop).unwrap();
    }
    let allocated = allocations() - start;
    let after = *stepper.stats();
    (
        allocated,
        after.jacobian_evals - before.jacobian_evals,
        after.lu_factorisations - before.lu_factorisations,
    )
}

fn assert_silent(grid: Grid, method: &str) {
    let (allocated, jacobians, lus) = count(grid, method);
    eprintln!("{grid:?} {method}: {allocated} allocations in {COUNTED} steps ({jacobians} Jacobians, {lus} LUs)");
    // The window must exercise the expensive paths, else "no allocation" proves little.
    assert!(lus > 0, "{grid:?} {method}: no factorisation in the window");
    assert_eq!(
        allocated, 0,
        "{grid:?} {method}: allocations in the step loop"
    );
}

#[test]
fn finite_volume_bdf() {
    assert_silent(Grid::FiniteVolume(100), "bdf");
}

#[test]
fn finite_volume_radau5() {
    assert_silent(Grid::FiniteVolume(100), "radau5");
}

#[test]
fn finite_volume_sdirk() {
    assert_silent(Grid::FiniteVolume(100), "sdirk");
}

#[test]
fn chebyshev_bdf() {
    assert_silent(Grid::Chebyshev(32), "bdf");
}

#[test]
fn chebyshev_radau5() {
    assert_silent(Grid::Chebyshev(32), "radau5");
}

#[test]
fn chebyshev_sdirk() {
    assert_silent(Grid::Chebyshev(32), "sdirk");
}
