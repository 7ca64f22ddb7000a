//! Values between Python and the library: Python arguments become TOML values (the form of a
//! scenario file, so that the library reads and checks them exactly as it reads a file), and
//! the library's JSON (the summary) and typed sweep rows become Python objects.

use poro_cli::sweep::values::Value as RowValue;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use toml::{Table, Value};

/// A Python value as a TOML value: bool, int, float, str, a sequence of them (list, tuple,
/// NumPy array) or a dict; `what` names it in a `TypeError`.
pub fn to_toml(value: &Bound<'_, PyAny>, what: &str) -> PyResult<Value> {
    if value.is_instance_of::<PyBool>() {
        return Ok(Value::Boolean(value.extract()?));
    }
    if value.is_instance_of::<PyInt>() {
        return Ok(Value::Integer(value.extract()?));
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(Value::Float(value.extract()?));
    }
    if value.is_instance_of::<PyString>() {
        return Ok(Value::String(value.extract()?));
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        return Ok(Value::Table(to_table(dict, what)?));
    }
    if let Ok(items) = value.try_iter() {
        return items
            .map(|item| to_toml(&item?, what))
            .collect::<PyResult<Vec<_>>>()
            .map(Value::Array);
    }
    // NumPy scalars: integers through `__index__`, then floats.
    if let Ok(i) = value.extract::<i64>() {
        return Ok(Value::Integer(i));
    }
    if let Ok(x) = value.extract::<f64>() {
        return Ok(Value::Float(x));
    }
    Err(PyTypeError::new_err(format!(
        "{what}: a value of type {} is not a scenario value (a number, a name, or a list of \
         numbers)",
        value.get_type().name()?
    )))
}

/// A dict of Python values as a TOML table; `None` values are left out (unset).
pub fn to_table(dict: &Bound<'_, PyDict>, what: &str) -> PyResult<Table> {
    let mut table = Table::new();
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("{what}: keys must be strings, found {key}"))
        })?;
        if value.is_none() {
            continue;
        }
        let converted = to_toml(&value, &format!("{what} `{key}`"))?;
        table.insert(key, converted);
    }
    Ok(table)
}

/// A JSON value as a Python object: `null` → `None`, numbers → `int` or `float`, objects →
/// `dict` (in order).
pub fn from_json<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        serde_json::Value::Null => py.None().into_bound(py),
        serde_json::Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        serde_json::Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
            (Some(u), _, _) => u.into_pyobject(py)?.into_any(),
            (None, Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, None, Some(x)) => PyFloat::new(py, x).into_any(),
            _ => py.None().into_bound(py),
        },
        serde_json::Value::String(s) => PyString::new(py, s).into_any(),
        serde_json::Value::Array(items) => {
            let items = items
                .iter()
                .map(|v| from_json(py, v))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        serde_json::Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, from_json(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// A typed field of a sweep row as a Python object (`None` for an empty field).
pub fn from_row_value<'py>(py: Python<'py>, value: &RowValue) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        RowValue::Missing => py.None().into_bound(py),
        RowValue::Integer(i) => i.into_pyobject(py)?.into_any(),
        RowValue::Number(x) => PyFloat::new(py, *x).into_any(),
        RowValue::Boolean(b) => PyBool::new(py, *b).to_owned().into_any(),
        RowValue::Text(s) => PyString::new(py, s).into_any(),
    })
}
