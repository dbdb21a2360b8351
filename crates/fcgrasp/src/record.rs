//! The field tables of the result and settings types: each is declared once with
//! [`record!`](crate::record!), and every other layer (the Python getters, `to_dict`,
//! the settings keywords, the batch columns) reads its fields, kinds and docs from it.
//!
//! A struct declared with `record!` implements [`Record`]: [`Record::fields`] lists
//! its columns (name, [`Kind`], whether it may be missing, doc) and
//! [`Record::values`] gives one [`Value`] per column, in the same order. A field's
//! column comes from its type ([`Column`]): a number or flag is one column, a list
//! of contacts is the six columns `n_fingers contacts edges t s normals`, a nested
//! record is one [`Kind::Record`] column, and a field marked `=> flatten` or
//! `=> inline` puts the nested record's columns in line.
//!
//! With the cargo feature `serde` the same declaration also derives `Serialize` and
//! `Deserialize`, under the same names (a field's public name when it has one), so
//! that a record pickles and a settings dict deserialises without another list.

use nalgebra::{Point2, Vector2, Vector3};

/// What a column holds, as the bindings present it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A flag.
    Bool,
    /// A count or index (non-negative, below 2^53).
    Count,
    /// A 64-bit seed (any `u64`).
    Seed,
    /// A real number; a non-finite value is written as null in JSON.
    Float,
    /// A name (an objective, an approach).
    Text,
    /// `(k, 2)` reals: points, vectors, `[best, mean]` rows.
    Points,
    /// `(k,)` reals.
    Floats,
    /// `(k,)` edge indices.
    Indices,
    /// `(k,)` flags.
    Flags,
    /// One point `(2,)`.
    Point,
    /// A matrix `(rows, columns)` of reals.
    Matrix,
    /// Pairs of edge indices (Nguyen's pairing `((e1, e2), (e3, e4))`).
    Pairs,
    /// A list of closed rings of points, each `(m, 2)` (a polygon's holes).
    Rings,
    /// A nested record (its columns are the record's own).
    Record,
    /// A list of nested records of one type (its columns are each record's own).
    Records,
}

impl Kind {
    /// The kind's name in the bindings' field tables (`"bool"`, `"count"`, ...).
    ///
    /// # Example
    /// ```
    /// assert_eq!(fcgrasp::record::Kind::Points.name(), "points");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Kind::Bool => "bool",
            Kind::Count => "count",
            Kind::Seed => "seed",
            Kind::Float => "float",
            Kind::Text => "text",
            Kind::Points => "points",
            Kind::Floats => "floats",
            Kind::Indices => "indices",
            Kind::Flags => "flags",
            Kind::Point => "point",
            Kind::Matrix => "matrix",
            Kind::Pairs => "pairs",
            Kind::Rings => "rings",
            Kind::Record => "record",
            Kind::Records => "records",
        }
    }
}

/// One column of a record's table.
#[derive(Debug, Clone, Copy)]
pub struct Field {
    /// The column's public name (Python attribute, dict key, batch column).
    pub name: &'static str,
    /// What it holds.
    pub kind: Kind,
    /// Whether the value may be missing (no focus, no equilibrium forces, an
    /// unset setting).
    pub optional: bool,
    /// What a null real stands for when a record is read back from JSON, where
    /// every non-finite real is null: NaN, or `inf` for `required_friction`.
    pub null_means: f64,
    /// One line: what it is, its unit and which way is better.
    pub doc: &'static str,
    /// For a [`Kind::Points`] column: a missing value shows as `(k, 2)` rows of NaN
    /// (no equilibrium forces: a force per finger, none known), not as None.
    pub missing_as_rows: bool,
    /// For a [`Kind::Record`] or [`Kind::Records`] column, the nested record's columns.
    pub nested: Option<fn() -> Vec<Field>>,
}

/// One column's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// [`Kind::Bool`].
    Bool(bool),
    /// [`Kind::Count`].
    Count(usize),
    /// [`Kind::Seed`].
    Seed(u64),
    /// [`Kind::Float`].
    Float(f64),
    /// [`Kind::Text`].
    Text(String),
    /// [`Kind::Points`].
    Points(Vec<[f64; 2]>),
    /// [`Kind::Floats`].
    Floats(Vec<f64>),
    /// [`Kind::Indices`].
    Indices(Vec<usize>),
    /// [`Kind::Flags`].
    Flags(Vec<bool>),
    /// [`Kind::Point`].
    Point([f64; 2]),
    /// [`Kind::Matrix`], by rows.
    Matrix(Vec<Vec<f64>>),
    /// [`Kind::Pairs`].
    Pairs(Vec<[usize; 2]>),
    /// [`Kind::Rings`].
    Rings(Vec<Vec<[f64; 2]>>),
    /// [`Kind::Record`]: the nested record's values, in its column order.
    Record(Vec<Value>),
    /// [`Kind::Records`]: each nested record's values, in its column order.
    Records(Vec<Vec<Value>>),
    /// An optional column without a value.
    Missing,
}

/// A struct declared with [`record!`](crate::record!): its columns and their values.
pub trait Record {
    /// The columns, in order.
    fn fields() -> Vec<Field>;
    /// One value per column of [`Record::fields`], in the same order.
    fn values(&self) -> Vec<Value>;
}

/// A field type and the column(s) it makes.
pub trait Column {
    /// Appends the column(s) of a field `name` with doc `doc` to `out`.
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>);
    /// Appends the value(s), one per column described.
    fn push(&self, out: &mut Vec<Value>);
}

/// A column of one `kind`, required.
///
/// # Example
/// ```
/// use fcgrasp::record::{field, Kind};
/// let mu = field("mu", Kind::Float, "Friction coefficient.", f64::NAN);
/// assert_eq!((mu.name, mu.kind, mu.doc), ("mu", Kind::Float, "Friction coefficient."));
/// assert!(!mu.optional && !mu.missing_as_rows && mu.nested.is_none());
/// assert!(mu.null_means.is_nan());
/// ```
pub fn field(name: &'static str, kind: Kind, doc: &'static str, null_means: f64) -> Field {
    Field {
        name,
        kind,
        optional: false,
        null_means,
        doc,
        missing_as_rows: false,
        nested: None,
    }
}

macro_rules! scalar_column {
    ($ty:ty, $kind:ident, |$x:ident| $value:expr) => {
        impl Column for $ty {
            fn describe(
                name: &'static str,
                doc: &'static str,
                null_means: f64,
                out: &mut Vec<Field>,
            ) {
                out.push(field(name, Kind::$kind, doc, null_means));
            }
            fn push(&self, out: &mut Vec<Value>) {
                let $x = self;
                out.push($value);
            }
        }
        impl Column for Option<$ty> {
            fn describe(
                name: &'static str,
                doc: &'static str,
                null_means: f64,
                out: &mut Vec<Field>,
            ) {
                out.push(Field {
                    optional: true,
                    ..field(name, Kind::$kind, doc, null_means)
                });
            }
            fn push(&self, out: &mut Vec<Value>) {
                match self {
                    Some($x) => out.push($value),
                    None => out.push(Value::Missing),
                }
            }
        }
    };
}

scalar_column!(bool, Bool, |x| Value::Bool(*x));
scalar_column!(usize, Count, |x| Value::Count(*x));
scalar_column!(u64, Seed, |x| Value::Seed(*x));
scalar_column!(f64, Float, |x| Value::Float(*x));
scalar_column!(Vec<f64>, Floats, |x| Value::Floats(x.clone()));
scalar_column!(Vec<bool>, Flags, |x| Value::Flags(x.clone()));
scalar_column!(Vec<usize>, Indices, |x| Value::Indices(x.clone()));
scalar_column!(Vec<[f64; 2]>, Points, |x| Value::Points(x.clone()));
scalar_column!(Vec<Vector2<f64>>, Points, |x| Value::Points(
    x.iter().map(|v| [v.x, v.y]).collect()
));
scalar_column!(Vec<Point2<f64>>, Points, |x| Value::Points(
    x.iter().map(|p| [p.x, p.y]).collect()
));
scalar_column!([f64; 2], Point, |x| Value::Point(*x));
scalar_column!(Point2<f64>, Point, |x| Value::Point([x.x, x.y]));
scalar_column!(Vector2<f64>, Point, |x| Value::Point([x.x, x.y]));
scalar_column!([f64; 3], Floats, |x| Value::Floats(x.to_vec()));
scalar_column!([f64; 4], Floats, |x| Value::Floats(x.to_vec()));
scalar_column!([usize; 4], Indices, |x| Value::Indices(x.to_vec()));
scalar_column!([Vector2<f64>; 3], Points, |x| Value::Points(
    x.iter().map(|v| [v.x, v.y]).collect()
));
scalar_column!([[usize; 2]; 2], Pairs, |x| Value::Pairs(x.to_vec()));
scalar_column!(Vec<Vec<[f64; 2]>>, Rings, |x| Value::Rings(x.clone()));
scalar_column!(String, Text, |x| Value::Text(x.clone()));
scalar_column!([Vector2<f64>; 4], Points, |x| Value::Points(
    x.iter().map(|v| [v.x, v.y]).collect()
));
scalar_column!([Vector2<f64>; 2], Points, |x| Value::Points(
    x.iter().map(|v| [v.x, v.y]).collect()
));
scalar_column!([Point2<f64>; 4], Points, |x| Value::Points(
    x.iter().map(|p| [p.x, p.y]).collect()
));
// Vectors of 3 as the columns of a 3 x 3 matrix (the wrench matrix).
scalar_column!([Vector3<f64>; 3], Matrix, |x| Value::Matrix(
    (0..3)
        .map(|row| x.iter().map(|w| w[row]).collect())
        .collect()
));

/// The column name closest to a misspelt `name`, to suggest in an error: one within
/// a third of its length in edit distance, or else the column whose doc begins
/// with `name` as a word (`friction` finds `mu`, "Friction coefficient ...").
///
/// # Example
/// ```
/// use fcgrasp::record::{closest, field, Kind};
/// let fields = [
///     field("mu", Kind::Float, "Friction coefficient.", f64::NAN),
///     field("population", Kind::Count, "Individuals per generation.", f64::NAN),
/// ];
/// assert_eq!(closest("populaton", &fields), Some("population"));
/// assert_eq!(closest("friction", &fields), Some("mu"));
/// assert_eq!(closest("colour", &fields), None);
/// ```
pub fn closest(name: &str, fields: &[Field]) -> Option<&'static str> {
    let near = fields
        .iter()
        .map(|f| (edit_distance(name, f.name), f.name))
        .min()
        .filter(|&(d, _)| d <= name.len().max(3) / 3)
        .map(|(_, n)| n);
    near.or_else(|| {
        let word = name.to_lowercase();
        fields
            .iter()
            .find(|f| {
                let doc = f.doc.to_lowercase();
                doc.strip_prefix(&word)
                    .is_some_and(|rest| !rest.starts_with(|c: char| c.is_alphanumeric()))
            })
            .map(|f| f.name)
    })
}

/// Levenshtein distance of two short names.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

/// Declares a struct whose fields are its record columns, and implements
/// [`Record`] (and [`Column`], as a nested record) for it.
///
/// Each field is `/// doc` lines, then `pub name: Type`, then optionally
/// `=> "public_name"` (its column and serde name when it differs from the Rust
/// name), `=> flatten` (the nested record's columns in line, and in line in serde:
/// the settings groups, given as flat keywords), `=> inline` (in line in the table,
/// nested in serde, so that a deserialisation error keeps the field's path),
/// `=> skip` (not a column, not serialised: set by the code, such as the seed a run
/// is given), `=> nan_rows` (a missing `(k, 2)` value shows as rows of NaN) or
/// `=> null_is_inf` (a null real read back means `inf`). Struct attributes pass through; with the
/// cargo feature `serde` it also derives `Serialize` and `Deserialize`.
///
/// # Example
/// ```
/// use fcgrasp::record::{Kind, Record, Value};
/// fcgrasp::record! {
///     /// A measured pair.
///     #[derive(Debug, Clone)]
///     pub struct Pair {
///         /// First value.
///         pub first: f64,
///         /// Second value, shown as `second_value`.
///         pub second: bool => "second_value",
///     }
/// }
/// let fields = Pair::fields();
/// assert_eq!(fields[1].name, "second_value");
/// assert_eq!(fields[1].kind, Kind::Bool);
/// assert_eq!(fields[0].doc, "First value.");
/// let pair = Pair { first: 0.5, second: true };
/// assert_eq!(pair.values(), vec![Value::Float(0.5), Value::Bool(true)]);
/// ```
#[macro_export]
macro_rules! record {
    (
        $(#[$meta:meta])*
        pub struct $name:ident {
            $(
                $(#[doc = $doc:literal])*
                pub $field:ident : $ty:ty $(=> $mark:tt)?
            ),* $(,)?
        }
    ) => {
        $crate::record!(@struct
            [$(#[$meta])* #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))] pub struct $name]
            []
            $( [$(#[doc = $doc])*] $field $ty [$($mark)?] )*
        );

        impl $crate::record::Record for $name {
            fn fields() -> Vec<$crate::record::Field> {
                let mut out = Vec::new();
                $(
                    $crate::record!(@describe out, $field, $ty, concat!($($doc),*).trim(), $($mark)?);
                )*
                out
            }
            fn values(&self) -> Vec<$crate::record::Value> {
                let mut out = Vec::new();
                $(
                    $crate::record!(@push out, self.$field, $ty, $($mark)?);
                )*
                out
            }
        }

        impl $crate::record::Column for $name {
            fn describe(
                name: &'static str,
                doc: &'static str,
                null_means: f64,
                out: &mut Vec<$crate::record::Field>,
            ) {
                out.push($crate::record::Field {
                    nested: Some(<$name as $crate::record::Record>::fields),
                    ..$crate::record::field(name, $crate::record::Kind::Record, doc, null_means)
                });
            }
            fn push(&self, out: &mut Vec<$crate::record::Value>) {
                out.push($crate::record::Value::Record($crate::record::Record::values(self)));
            }
        }
    };

    // The struct itself, one field at a time, with the serde attribute of its marker.
    (@struct [$($head:tt)*] [$($done:tt)*]) => {
        $($head)* { $($done)* }
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [flatten] $($rest:tt)*) => {
        $crate::record!(@struct $head
            [$($done)* $($doc)* #[cfg_attr(feature = "serde", serde(flatten))] pub $field: $ty,] $($rest)*);
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [nan_rows] $($rest:tt)*) => {
        $crate::record!(@struct $head [$($done)* $($doc)* pub $field: $ty,] $($rest)*);
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [skip] $($rest:tt)*) => {
        $crate::record!(@struct $head
            [$($done)* $($doc)* #[cfg_attr(feature = "serde", serde(skip))] pub $field: $ty,] $($rest)*);
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [inline] $($rest:tt)*) => {
        $crate::record!(@struct $head [$($done)* $($doc)* pub $field: $ty,] $($rest)*);
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [$public:literal] $($rest:tt)*) => {
        $crate::record!(@struct $head
            [$($done)* $($doc)* #[cfg_attr(feature = "serde", serde(rename = $public))] pub $field: $ty,] $($rest)*);
    };
    (@struct $head:tt [$($done:tt)*] [$($doc:tt)*] $field:ident $ty:ty [$($mark:ident)?] $($rest:tt)*) => {
        $crate::record!(@struct $head [$($done)* $($doc)* pub $field: $ty,] $($rest)*);
    };

    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, flatten) => {
        $out.extend(<$ty as $crate::record::Record>::fields());
    };
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, skip) => {};
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, nan_rows) => {
        <$ty as $crate::record::Column>::describe(stringify!($field), $doc, f64::NAN, &mut $out);
        if let Some(last) = $out.last_mut() {
            last.missing_as_rows = true;
        }
    };
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, inline) => {
        $out.extend(<$ty as $crate::record::Record>::fields());
    };
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, null_is_inf) => {
        <$ty as $crate::record::Column>::describe(stringify!($field), $doc, f64::INFINITY, &mut $out);
    };
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr, $public:literal) => {
        <$ty as $crate::record::Column>::describe($public, $doc, f64::NAN, &mut $out);
    };
    (@describe $out:ident, $field:ident, $ty:ty, $doc:expr,) => {
        <$ty as $crate::record::Column>::describe(stringify!($field), $doc, f64::NAN, &mut $out);
    };

    (@push $out:ident, $value:expr, $ty:ty, flatten) => {
        $out.extend($crate::record::Record::values(&$value));
    };
    (@push $out:ident, $value:expr, $ty:ty, skip) => {};
    (@push $out:ident, $value:expr, $ty:ty, inline) => {
        $out.extend($crate::record::Record::values(&$value));
    };
    (@push $out:ident, $value:expr, $ty:ty, $($mark:tt)?) => {
        $crate::record::Column::push(&$value, &mut $out);
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    crate::record! {
        /// Settings of a part.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Inner {
            /// Its length.
            pub length: Option<f64> => "inner_length",
            /// Its count.
            pub count: usize,
        }
    }

    crate::record! {
        /// A record with every marker.
        #[derive(Debug, Clone, PartialEq)]
        pub struct Outer {
            /// The friction it needs.
            pub friction: f64 => null_is_inf,
            /// The part's settings, in line.
            pub inner: Inner => flatten,
            /// The part again, nested.
            pub nested: Inner,
            /// Where it meets, if anywhere.
            pub focus: Option<Point2<f64>>,
        }
    }

    #[test]
    fn columns_follow_the_markers_in_declaration_order() {
        let fields = Outer::fields();
        let names: Vec<_> = fields.iter().map(|f| f.name).collect();
        assert_eq!(
            names,
            ["friction", "inner_length", "count", "nested", "focus"]
        );
        assert_eq!(fields[0].null_means, f64::INFINITY);
        assert!(fields[1].null_means.is_nan());
        assert_eq!(
            (fields[1].kind, fields[1].optional, fields[1].doc),
            (Kind::Float, true, "Its length.")
        );
        assert_eq!(fields[3].kind, Kind::Record);
        assert_eq!((fields[4].kind, fields[4].optional), (Kind::Point, true));
    }

    #[test]
    fn values_match_the_columns_one_to_one() {
        let inner = Inner {
            length: None,
            count: 3,
        };
        let outer = Outer {
            friction: f64::INFINITY,
            inner,
            nested: Inner {
                length: Some(2.0),
                ..inner
            },
            focus: Some(Point2::new(1.0, -1.0)),
        };
        assert_eq!(
            outer.values(),
            vec![
                Value::Float(f64::INFINITY),
                Value::Missing,
                Value::Count(3),
                Value::Record(vec![Value::Float(2.0), Value::Count(3)]),
                Value::Point([1.0, -1.0]),
            ]
        );
        assert_eq!(Outer::fields().len(), outer.values().len());
    }
}
