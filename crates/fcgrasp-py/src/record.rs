//! Record columns as Python objects: the field tables, the getters (numpy arrays),
//! `to_dict` (plain JSON values) and the properties installed on the result classes,
//! all read from the core's `Record` declarations.

use fcgrasp::record::{Field, Kind, Record, Value};
use fcgrasp::{Polygon, PolygonFrame};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple, PyType};
use pyo3::IntoPyObjectExt;
use pyo3::PyClass;
use std::sync::OnceLock;

/// A result on a polygon, as the Python classes hold it: the polygon's frame and the
/// core's record, whose columns follow one another, and their values, made once.
pub struct Framed<T> {
    /// The core's result.
    pub inner: T,
    /// The polygon's vertices, centroid and `rho`.
    pub frame: PolygonFrame,
    values: OnceLock<Vec<Value>>,
}

impl<T: Record> Framed<T> {
    /// `inner`, a result on `polygon`.
    pub fn new(inner: T, polygon: &Polygon) -> Self {
        Framed {
            inner,
            frame: PolygonFrame::of(polygon),
            values: OnceLock::new(),
        }
    }

    /// The columns: the frame's, then the record's.
    pub fn fields() -> Vec<Field> {
        let mut fields = PolygonFrame::fields();
        fields.extend(T::fields());
        fields
    }

    /// One value per column of [`Framed::fields`].
    pub fn values(&self) -> &[Value] {
        self.values.get_or_init(|| {
            let mut values = self.frame.values();
            values.extend(self.inner.values());
            values
        })
    }
}

/// The field table as a tuple of `(name, kind, optional, null_means, doc,
/// missing_as_rows)` tuples.
pub fn field_table<'py>(py: Python<'py>, fields: &[Field]) -> PyResult<Bound<'py, PyTuple>> {
    let rows = fields
        .iter()
        .map(|f| {
            let row = (
                f.name,
                f.kind.name(),
                f.optional,
                f.null_means,
                f.doc,
                f.missing_as_rows,
            );
            row.into_bound_py_any(py)
        })
        .collect::<PyResult<Vec<_>>>()?;
    PyTuple::new(py, rows)
}

fn points_array<'py>(py: Python<'py>, rows: &[[f64; 2]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat)
        .reshape([rows.len(), 2])?
        .into_any())
}

/// The getter's value: numbers as Python numbers, lists as numpy arrays. A missing
/// value is `None`, or a `(rows, 2)` array of NaN for a column marked so (no
/// equilibrium forces); a nested record is its `to_dict`.
pub fn to_python<'py>(
    py: Python<'py>,
    field: &Field,
    value: &Value,
    rows: usize,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Bool(x) => x.into_bound_py_any(py)?,
        Value::Count(x) => x.into_bound_py_any(py)?,
        Value::Seed(x) => x.into_bound_py_any(py)?,
        Value::Float(x) => x.into_bound_py_any(py)?,
        Value::Text(x) => x.into_bound_py_any(py)?,
        Value::Points(x) => points_array(py, x)?,
        Value::Floats(x) => PyArray1::from_slice(py, x).into_any(),
        Value::Indices(x) => {
            PyArray1::from_vec(py, x.iter().map(|&i| i as i64).collect()).into_any()
        }
        Value::Flags(x) => PyArray1::from_slice(py, x).into_any(),
        Value::Point(x) => PyArray1::from_slice(py, x).into_any(),
        Value::Matrix(rows) => {
            let columns = rows.first().map_or(0, Vec::len);
            let flat: Vec<f64> = rows.iter().flatten().copied().collect();
            PyArray1::from_vec(py, flat)
                .reshape([rows.len(), columns])?
                .into_any()
        }
        Value::Pairs(pairs) => {
            let tuples = pairs
                .iter()
                .map(|p| PyTuple::new(py, p))
                .collect::<PyResult<Vec<_>>>()?;
            PyTuple::new(py, tuples)?.into_any()
        }
        Value::Rings(rings) => {
            let arrays = rings
                .iter()
                .map(|ring| points_array(py, ring))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, arrays)?.into_any()
        }
        Value::Record(_) | Value::Records(_) => to_json(py, field, value)?,
        Value::Missing if field.missing_as_rows => {
            points_array(py, &vec![[f64::NAN, f64::NAN]; rows])?
        }
        Value::Missing => py.None().into_bound(py),
    })
}

fn finite<'py>(py: Python<'py>, x: f64) -> PyResult<Bound<'py, PyAny>> {
    if x.is_finite() {
        x.into_bound_py_any(py)
    } else {
        Ok(py.None().into_bound(py))
    }
}

fn json_rows<'py>(py: Python<'py>, rows: &[[f64; 2]]) -> PyResult<Bound<'py, PyAny>> {
    let items = rows
        .iter()
        .map(|r| Ok(PyList::new(py, [finite(py, r[0])?, finite(py, r[1])?])?.into_any()))
        .collect::<PyResult<Vec<_>>>()?;
    Ok(PyList::new(py, items)?.into_any())
}

fn json_floats<'py>(py: Python<'py>, xs: &[f64]) -> PyResult<Bound<'py, PyAny>> {
    let items = xs
        .iter()
        .map(|&x| finite(py, x))
        .collect::<PyResult<Vec<_>>>()?;
    Ok(PyList::new(py, items)?.into_any())
}

/// The value in `to_dict`: JSON-ready (lists, numbers, strings, None); every
/// non-finite real is None.
pub fn to_json<'py>(py: Python<'py>, field: &Field, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Float(x) => finite(py, *x)?,
        Value::Points(x) => json_rows(py, x)?,
        Value::Floats(x) => json_floats(py, x)?,
        Value::Point(x) => json_floats(py, x)?,
        Value::Matrix(rows) => {
            let items = rows
                .iter()
                .map(|row| json_floats(py, row))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Indices(x) => PyList::new(py, x)?.into_any(),
        Value::Pairs(pairs) => {
            let lists = pairs
                .iter()
                .map(|p| PyList::new(py, p))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, lists)?.into_any()
        }
        Value::Flags(x) => PyList::new(py, x)?.into_any(),
        Value::Rings(rings) => {
            let items = rings
                .iter()
                .map(|ring| json_rows(py, ring))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Record(values) => {
            let nested = field.nested.map(|f| f()).unwrap_or_default();
            dict(py, &nested, values)?.into_any()
        }
        Value::Records(records) => {
            let nested = field.nested.map(|f| f()).unwrap_or_default();
            let items = records
                .iter()
                .map(|values| dict(py, &nested, values))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Missing => py.None().into_bound(py),
        other => to_python(py, field, other, 0)?,
    })
}

/// `to_dict` of a record: one key per column, in order.
pub fn dict<'py>(
    py: Python<'py>,
    fields: &[Field],
    values: &[Value],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (field, value) in fields.iter().zip(values) {
        d.set_item(field.name, to_json(py, field, value)?)?;
    }
    Ok(d)
}

/// A Python class whose columns are a core record's: its properties and `to_dict`
/// come from [`RecordClass::fields`] and [`RecordClass::values`].
pub trait RecordClass: PyClass<Frozen = pyo3::pyclass::boolean_struct::True> + Sync {
    /// The columns, in order.
    fn fields() -> &'static [Field];
    /// One value per column.
    fn values(&self) -> std::borrow::Cow<'_, [Value]>;
    /// The rows of a missing `(k, 2)` column shown as NaN (the number of contacts).
    fn rows(&self) -> usize {
        0
    }
    /// `to_dict`: one JSON-ready value per column.
    fn record_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        dict(py, Self::fields(), &self.values())
    }
}

/// The value of column `index` of the instance `obj` (the properties' getter).
fn column<C: RecordClass>(obj: &Bound<'_, PyAny>, index: usize) -> PyResult<Py<PyAny>> {
    let this = obj.cast::<C>()?.get();
    to_python(
        obj.py(),
        &C::fields()[index],
        &this.values()[index],
        this.rows(),
    )
    .map(Bound::unbind)
}

/// Installs one read-only property on the class `C` for each of its columns from
/// `first` on, with the column's doc.
pub fn install<C: RecordClass>(py: Python<'_>, first: usize) -> PyResult<()> {
    install_properties(&py.get_type::<C>(), C::fields(), first, column::<C>)
}

fn install_properties(
    class: &Bound<'_, PyType>,
    fields: &[Field],
    first: usize,
    column: fn(&Bound<'_, PyAny>, usize) -> PyResult<Py<PyAny>>,
) -> PyResult<()> {
    let py = class.py();
    let property = py.import("builtins")?.getattr("property")?;
    for (index, field) in fields.iter().enumerate().skip(first) {
        let getter = pyo3::types::PyCFunction::new_closure(
            py,
            None,
            None,
            move |args: &Bound<'_, PyTuple>, _kwargs: Option<&Bound<'_, PyDict>>| {
                column(&args.get_item(0)?, index)
            },
        )?;
        let doc = format!("{} ({})", field.doc, field.kind.name());
        class.setattr(
            field.name,
            property.call1((getter, py.None(), py.None(), doc))?,
        )?;
    }
    Ok(())
}

/// A core value as plain Python data (dicts, lists, numbers), through serde:
/// the pickled state of a result, exact to the bit.
pub fn state<'py, T: serde::Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    Ok(pythonize::pythonize(py, value)?)
}

/// What `__reduce__` returns for a result: the restoring function of `_core` and
/// its arguments, the polygon's vertices and the result's state.
pub type Reduced<'py> = (Bound<'py, PyAny>, (Bound<'py, PyAny>, Bound<'py, PyAny>));

/// `__reduce__` of a result on a polygon with `vertices`, rebuilt by `_core.<restore>`.
pub fn reduce<'py, T: serde::Serialize>(
    py: Python<'py>,
    restore: &str,
    frame: &PolygonFrame,
    value: &T,
) -> PyResult<Reduced<'py>> {
    let restore = py.import("fcgrasp._core")?.getattr(restore)?;
    let polygon = (&frame.vertices, &frame.holes);
    Ok((restore, (state(py, &polygon)?, state(py, value)?)))
}

/// The polygon of a result pickled by [`reduce`]: its exterior and holes (or, from
/// an older pickle, its vertices alone), validated again.
pub fn polygon_from_state(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Polygon> {
    let (vertices, holes): (Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>) =
        match from_state::<(Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>)>(state) {
            Ok(rings) => rings,
            Err(_) => (from_state(state)?, Vec::new()),
        };
    use crate::error::IntoPyResult;
    Polygon::with_holes(&vertices, &holes).py(py)
}

/// A core value back from [`state`]'s data.
pub fn from_state<T: serde::de::DeserializeOwned>(state: &Bound<'_, PyAny>) -> PyResult<T> {
    deserialize(state).map_err(|err| {
        pyo3::exceptions::PyValueError::new_err(format!("not a pickled fcgrasp object: {err}"))
    })
}

/// Deserialises `data`; the error names the path of the field at fault
/// (`analysis.mu: invalid type ...`).
fn deserialize<T: serde::de::DeserializeOwned>(data: &Bound<'_, PyAny>) -> Result<T, String> {
    let mut input = pythonize::Depythonizer::from_object(data);
    serde_path_to_error::deserialize(&mut input).map_err(|err| {
        let path = err.path().to_string();
        let inner = err.into_inner().to_string();
        // The core's own messages name their argument already.
        if path == "." || inner.starts_with("invalid argument") {
            inner
        } else {
            format!("{path}: {inner}")
        }
    })
}

/// Settings given by keyword over the core's defaults: each key must be a column
/// of `T` (a `TypeError` names the closest one otherwise); the core's checks of
/// the values come after, in `validate`.
pub fn settings_over_defaults<T>(py: Python<'_>, given: Option<&Bound<'_, PyDict>>) -> PyResult<T>
where
    T: Default + serde::Serialize + serde::de::DeserializeOwned + fcgrasp::record::Record,
{
    // Nothing given: the defaults themselves, without their round trip through a dict.
    if given.is_none_or(|given| given.is_empty()) {
        return Ok(T::default());
    }
    let defaults = state(py, &T::default())?.cast_into::<PyDict>()?;
    let merged = defaults.copy()?;
    let fields = T::fields();
    if let Some(given) = given {
        for (key, value) in given.iter() {
            let name: String = key.extract()?;
            let Some(field) = fields.iter().find(|f| f.name == name) else {
                let names: Vec<&str> = fields.iter().map(|f| f.name).collect();
                let hint = fcgrasp::record::closest(&name, &fields)
                    .map(|n| format!("did you mean `{n}`? "))
                    .unwrap_or_default();
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "unknown option `{name}`; {hint}the options are {}",
                    names.join(", ")
                )));
            };
            // A bool is an int to Python, but never a count or a real here.
            if value.is_instance_of::<pyo3::types::PyBool>() && field.kind != Kind::Bool {
                return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                    "{name} must be {}, got bool",
                    if field.kind == Kind::Text {
                        "a string"
                    } else {
                        "a number"
                    }
                )));
            }
            merged.set_item(key, value)?;
        }
    }
    deserialize(merged.as_any()).map_err(|message| {
        // A setting in a flattened group loses its path in serde: find it by trying
        // the given settings one at a time over the defaults.
        let culprit = given.and_then(|given| {
            given.iter().find_map(|(key, value)| {
                let alone = defaults.copy().ok()?;
                alone.set_item(&key, value).ok()?;
                deserialize::<T>(alone.as_any())
                    .err()
                    .map(|err| (key.to_string(), err))
            })
        });
        let message = match culprit {
            Some((_, err)) if err.starts_with("invalid argument") => err,
            Some((name, err)) => format!("invalid argument `{name}`: {err}"),
            None => message,
        };
        crate::error::exception(py, "InvalidArgumentError", message)
    })
}

/// Issues a `DeprecationWarning` with `message`.
pub fn deprecated(py: Python<'_>, message: &str) -> PyResult<()> {
    let message = std::ffi::CString::new(message)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    PyErr::warn(
        py,
        &py.get_type::<pyo3::exceptions::PyDeprecationWarning>(),
        &message,
        1,
    )
}
