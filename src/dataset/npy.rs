//! NumPy `.npy` files of pickled objects, as `np.save(path, obj, allow_pickle=True)` writes
//! them: the header (read and written by the `npyz` crate) says dtype `|O` and a shape, and a
//! pickle of the object array follows ([`super::pickle`]).

use super::pickle::{self, ArrayData, NdArray, PyValue};
use super::DatasetError;
use std::io::Cursor;
use std::path::Path;

/// Largest accepted `.npy` file.
pub const MAX_NPY_BYTES: u64 = 1 << 30;

/// The object array an `.npy` file holds: its shape and its items.
pub fn read_npy(path: &Path) -> Result<NdArray, DatasetError> {
    let bytes = crate::format::read_bytes(path, MAX_NPY_BYTES, "a NumPy .npy file")
        .map_err(|e| DatasetError::file(path, e.to_string()))?;
    let mut cursor = Cursor::new(&bytes[..]);
    let header = npyz::NpyHeader::from_reader(&mut cursor)
        .map_err(|e| DatasetError::file(path, format!("not a NumPy .npy file: {e}")))?;
    let shape: Vec<usize> = header.shape().iter().map(|&d| d as usize).collect();
    if !header.uses_pickled_array() {
        return Err(DatasetError::file(
            path,
            format!(
                "holds a numeric array (dtype {}), not the pickled objects (dtype |O) the dataset formats save",
                header.dtype().descr()
            ),
        ));
    }
    let body = &bytes[cursor.position() as usize..];
    let value = pickle::read(body)
        .map_err(|e| DatasetError::file(path, format!("its pickled objects: {e}")))?;
    match value {
        PyValue::Array(array @ NdArray {
            data: ArrayData::Objects(_),
            ..
        }) if array.shape == shape => Ok(array),
        PyValue::Array(array) => Err(DatasetError::file(
            path,
            format!(
                "the pickled array (shape {:?}, dtype {}) is not the object array of shape {shape:?} its header announces",
                array.shape, array.dtype
            ),
        )),
        other => Err(DatasetError::file(
            path,
            format!("the pickle holds {}, not a NumPy array", other.kind()),
        )),
    }
}

/// The single object of a 0-d object array (`np.save(path, a_dict)`).
pub fn read_npy_item(path: &Path) -> Result<PyValue, DatasetError> {
    let array = read_npy(path)?;
    match array.data {
        ArrayData::Objects(mut items) if array.shape.is_empty() && items.len() == 1 => {
            Ok(items.remove(0))
        }
        _ => Err(DatasetError::file(
            path,
            format!(
                "holds an array of shape {:?}, not the single object (shape ()) that np.save of a dict writes",
                array.shape
            ),
        )),
    }
}

/// The bytes of an `.npy` file holding `items` as an object array of `shape` (`[]` for one
/// object, as `np.save(path, a_dict)` writes; `[n]` for a list).
pub fn npy_bytes(shape: &[usize], items: Vec<PyValue>) -> Vec<u8> {
    use npyz::WriterBuilder;
    let dims: Vec<u64> = shape.iter().map(|&d| d as u64).collect();
    let dtype = npyz::DType::Plain("|O".parse().expect("a valid type string"));
    let mut out = Vec::new();
    npyz::WriteOptions::new_header_only()
        .dtype(dtype)
        .shape(&dims)
        .writer(&mut out)
        .write_header_only()
        .expect("writing to memory");
    out.extend(pickle::write(&PyValue::Array(NdArray {
        shape: shape.to_vec(),
        dtype: "|O".into(),
        data: ArrayData::Objects(items),
    })));
    out
}
