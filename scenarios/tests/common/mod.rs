//! A record kept in memory, shared by the scenario tests.

use dobc_io::RowSink;

/// Every row of a run, with its column names (fine for tests).
#[derive(Default)]
pub struct Rows {
    pub names: Vec<String>,
    pub rows: Vec<Vec<Option<f64>>>,
}

impl RowSink for Rows {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        self.names = names.to_vec();
        Ok(())
    }
    fn row(&mut self, values: &[Option<f64>]) -> std::io::Result<()> {
        self.rows.push(values.to_vec());
        Ok(())
    }
}

#[allow(dead_code)] // each test binary uses its own subset
impl Rows {
    /// Index of column `name`.
    pub fn index(&self, name: &str) -> usize {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    }
    /// The last row's value of column `name`.
    pub fn last(&self, name: &str) -> f64 {
        self.rows.last().unwrap()[self.index(name)].unwrap()
    }
    /// Every row's value of column `name`.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self.index(name);
        self.rows.iter().map(|r| r[i].unwrap()).collect()
    }
}

/// Runs `spec` (called `name` in messages) over its 30 s at h = 10⁻³ and
/// checks that its final ‖x − x_d‖ is at most `bound`.
#[allow(dead_code)] // each test binary uses its own subset
pub fn assert_final_error_within(name: &str, spec: &dobc_scenarios::ScenarioSpec, bound: f64) {
    let mut rows = Rows::default();
    let s = dobc_scenarios::run(spec, 1, &mut rows).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(s.steps, 30_001, "{name}");
    assert!(
        s.final_error <= bound,
        "{name}: final error {:e} > {bound:e}",
        s.final_error
    );
}
