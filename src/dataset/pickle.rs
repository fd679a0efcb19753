//! The Python pickles inside NumPy object arrays: read (protocols 2 to 5, the opcodes Python
//! and NumPy write for built-in values and arrays) and write (protocol 2).
//!
//! `np.save` of a list of dicts, or of a dict, writes a `.npy` header with dtype `|O` and then
//! `pickle.dump(array)`. Reading runs the pickle machine without executing anything: a global
//! (`numpy.core.multiarray._reconstruct`, `numpy.dtype`, ...) becomes a named placeholder, a
//! call (`REDUCE`, `NEWOBJ`) an object holding its class and arguments, `BUILD` sets its state;
//! [`PyValue::from_object`] then turns NumPy's arrays, dtypes and scalars into values and
//! refuses any other class by name. Objects live in an arena, so a memoised list that is
//! appended to later (as the pickler writes them) is one object. A stream larger than its input
//! cannot make more objects than it has bytes, and the conversion to values stops at
//! [`MAX_DEPTH`] levels (a cyclic pickle is an error, not a hang).

use std::collections::HashMap;

/// The deepest nesting of values converted.
pub const MAX_DEPTH: usize = 64;

/// A Python value as the dataset formats use them.
#[derive(Debug, Clone, PartialEq)]
pub enum PyValue {
    /// `None`.
    None,
    /// A bool.
    Bool(bool),
    /// An int (within i64).
    Int(i64),
    /// A float.
    Float(f64),
    /// A str.
    Str(String),
    /// A bytes object.
    Bytes(Vec<u8>),
    /// A list or tuple.
    List(Vec<PyValue>),
    /// A dict, in insertion order.
    Dict(Vec<(PyValue, PyValue)>),
    /// A NumPy array.
    Array(NdArray),
}

/// A NumPy array: its shape and its elements in C order, numbers as f64 (every bool, integer
/// and float dtype up to 64 bits converts exactly or, for 64-bit integers beyond 2⁵³, to the
/// nearest f64), or Python objects.
#[derive(Debug, Clone, PartialEq)]
pub struct NdArray {
    /// The shape.
    pub shape: Vec<usize>,
    /// The dtype as NumPy writes it (`<f8`, `<f4`, `|O`, ...).
    pub dtype: String,
    /// The elements.
    pub data: ArrayData,
}

/// An array's elements.
#[derive(Debug, Clone, PartialEq)]
pub enum ArrayData {
    /// A numeric dtype's values.
    Numbers(Vec<f64>),
    /// An object array's values.
    Objects(Vec<PyValue>),
}

impl PyValue {
    /// The value of a dict's key `key` (a str).
    pub fn get(&self, key: &str) -> Option<&PyValue> {
        match self {
            PyValue::Dict(items) => items
                .iter()
                .find(|(k, _)| matches!(k, PyValue::Str(s) if s == key))
                .map(|(_, v)| v),
            _ => None,
        }
    }

    /// What kind of value this is, for messages.
    pub fn kind(&self) -> &'static str {
        match self {
            PyValue::None => "None",
            PyValue::Bool(_) => "a bool",
            PyValue::Int(_) => "an int",
            PyValue::Float(_) => "a float",
            PyValue::Str(_) => "a str",
            PyValue::Bytes(_) => "bytes",
            PyValue::List(_) => "a list",
            PyValue::Dict(_) => "a dict",
            PyValue::Array(_) => "an array",
        }
    }
}

/// An object of the pickle machine.
#[derive(Debug, Clone)]
enum Object {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    Bytes(Vec<u8>),
    List(Vec<usize>),
    Tuple(Vec<usize>),
    Dict(Vec<(usize, usize)>),
    /// A module global, not called.
    Global(String, String),
    /// An instance: its class, the arguments it was made with, its state (`BUILD`).
    Instance {
        class: (String, String),
        args: Vec<usize>,
        state: Option<usize>,
    },
}

/// Why a pickle cannot be read.
pub type PickleError = String;

/// The machine's state while reading.
struct Machine<'a> {
    bytes: &'a [u8],
    at: usize,
    objects: Vec<Object>,
    stack: Vec<usize>,
    marks: Vec<usize>,
    memo: HashMap<u64, usize>,
}

impl<'a> Machine<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], PickleError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("the pickle ends inside a value at byte {}", self.at))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn le(&mut self, n: usize) -> Result<u64, PickleError> {
        let b = self.take(n)?;
        Ok(b.iter()
            .rev()
            .fold(0u64, |acc, &x| (acc << 8) | u64::from(x)))
    }

    fn line(&mut self) -> Result<&'a str, PickleError> {
        let rest = &self.bytes[self.at..];
        let n = rest
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("a text opcode without its end of line")?;
        let line = std::str::from_utf8(&rest[..n]).map_err(|_| "a text opcode is not UTF-8")?;
        self.at += n + 1;
        Ok(line)
    }

    fn push(&mut self, object: Object) {
        self.objects.push(object);
        self.stack.push(self.objects.len() - 1);
    }

    fn pop(&mut self) -> Result<usize, PickleError> {
        if self.marks.last().is_some_and(|&m| m >= self.stack.len()) {
            return Err("a value taken across a MARK".into());
        }
        self.stack.pop().ok_or_else(|| "the stack is empty".into())
    }

    fn pop_mark(&mut self) -> Result<Vec<usize>, PickleError> {
        let mark = self.marks.pop().ok_or("no MARK to pop to")?;
        Ok(self.stack.split_off(mark))
    }

    fn top(&self) -> Result<usize, PickleError> {
        self.stack
            .last()
            .copied()
            .ok_or_else(|| "the stack is empty".into())
    }

    fn memo_get(&mut self, key: u64) -> Result<(), PickleError> {
        let id = *self
            .memo
            .get(&key)
            .ok_or_else(|| format!("memo entry {key} is read before it is written"))?;
        self.stack.push(id);
        Ok(())
    }

    fn string(&mut self, n: usize) -> Result<(), PickleError> {
        let b = self.take(n)?;
        let s = std::str::from_utf8(b).map_err(|_| "a str is not UTF-8")?;
        self.push(Object::Str(s.to_string()));
        Ok(())
    }

    fn length(&mut self, n: usize) -> Result<usize, PickleError> {
        let len = self.le(n)?;
        usize::try_from(len).map_err(|_| "a length beyond memory".to_string())
    }

    fn extend_list(&mut self, list: usize, items: Vec<usize>) -> Result<(), PickleError> {
        match &mut self.objects[list] {
            Object::List(v) => {
                v.extend(items);
                Ok(())
            }
            _ => Err("APPEND to something that is not a list".into()),
        }
    }

    fn extend_dict(&mut self, dict: usize, items: Vec<usize>) -> Result<(), PickleError> {
        if items.len() % 2 != 0 {
            return Err("SETITEMS with a key and no value".into());
        }
        match &mut self.objects[dict] {
            Object::Dict(v) => {
                v.extend(items.chunks(2).map(|c| (c[0], c[1])));
                Ok(())
            }
            _ => Err("SETITEM on something that is not a dict".into()),
        }
    }

    fn call(&mut self, callable: usize, args: usize) -> Result<(), PickleError> {
        let class = match &self.objects[callable] {
            Object::Global(m, n) => (m.clone(), n.clone()),
            _ => return Err("a call of something that is not a global".into()),
        };
        let args = match &self.objects[args] {
            Object::Tuple(a) => a.clone(),
            _ => return Err("a call whose arguments are not a tuple".into()),
        };
        self.push(Object::Instance {
            class,
            args,
            state: None,
        });
        Ok(())
    }

    /// Runs to `STOP`; returns the object left.
    fn run(&mut self) -> Result<usize, PickleError> {
        loop {
            let at = self.at;
            let op = *self.take(1)?.first().expect("one byte");
            let step = self.step(op);
            match step {
                Ok(true) => return self.pop(),
                Ok(false) => {}
                Err(e) => return Err(format!("{e} (opcode 0x{op:02x} at byte {at})")),
            }
        }
    }

    /// One opcode; `true` at `STOP`.
    fn step(&mut self, op: u8) -> Result<bool, PickleError> {
        match op {
            0x80 => {
                let version = self.le(1)?;
                if version > 5 {
                    return Err(format!("pickle protocol {version} (known: up to 5)"));
                }
            }
            0x95 => {
                self.le(8)?;
            }
            b'.' => return Ok(true),
            b'(' => self.marks.push(self.stack.len()),
            b'0' => {
                self.pop()?;
            }
            b'1' => {
                self.pop_mark()?;
            }
            b'2' => {
                let t = self.top()?;
                self.stack.push(t);
            }
            b'p' => {
                let key = self.line()?.parse().map_err(|_| "a bad PUT index")?;
                let t = self.top()?;
                self.memo.insert(key, t);
            }
            b'q' | b'r' => {
                let key = self.le(if op == b'q' { 1 } else { 4 })?;
                let t = self.top()?;
                self.memo.insert(key, t);
            }
            0x94 => {
                let key = self.memo.len() as u64;
                let t = self.top()?;
                self.memo.insert(key, t);
            }
            b'g' => {
                let key = self.line()?.parse().map_err(|_| "a bad GET index")?;
                self.memo_get(key)?;
            }
            b'h' | b'j' => {
                let key = self.le(if op == b'h' { 1 } else { 4 })?;
                self.memo_get(key)?;
            }
            b'N' => self.push(Object::None),
            0x88 => self.push(Object::Bool(true)),
            0x89 => self.push(Object::Bool(false)),
            b'I' => {
                let line = self.line()?;
                let object = match line {
                    "00" => Object::Bool(false),
                    "01" => Object::Bool(true),
                    _ => Object::Int(line.parse().map_err(|_| "a bad INT")?),
                };
                self.push(object);
            }
            b'L' => {
                let line = self.line()?.trim_end_matches('L');
                self.push(Object::Int(
                    line.parse().map_err(|_| "an int beyond 64 bits")?,
                ));
            }
            b'J' => {
                let v = self.le(4)? as u32 as i32;
                self.push(Object::Int(i64::from(v)));
            }
            b'K' => {
                let v = self.le(1)?;
                self.push(Object::Int(v as i64));
            }
            b'M' => {
                let v = self.le(2)?;
                self.push(Object::Int(v as i64));
            }
            0x8a | 0x8b => {
                let n = if op == 0x8a {
                    self.le(1)? as usize
                } else {
                    self.length(4)?
                };
                if n > 8 {
                    return Err("an int beyond 64 bits".into());
                }
                let b = self.take(n)?;
                let mut v: i64 = b
                    .iter()
                    .rev()
                    .fold(0u64, |acc, &x| (acc << 8) | u64::from(x)) as i64;
                if n > 0 && n < 8 && b[n - 1] & 0x80 != 0 {
                    v -= 1i64 << (8 * n);
                }
                self.push(Object::Int(v));
            }
            b'F' => {
                let v = self.line()?.parse().map_err(|_| "a bad FLOAT")?;
                self.push(Object::Float(v));
            }
            b'G' => {
                let b = self.take(8)?;
                self.push(Object::Float(f64::from_be_bytes(
                    b.try_into().expect("8 bytes"),
                )));
            }
            0x8c => {
                let n = self.length(1)?;
                self.string(n)?;
            }
            b'X' => {
                let n = self.length(4)?;
                self.string(n)?;
            }
            0x8d => {
                let n = self.length(8)?;
                self.string(n)?;
            }
            b'U' | b'T' => {
                // Python 2 str: bytes, read as Latin-1 text.
                let n = self.length(if op == b'U' { 1 } else { 4 })?;
                let b = self.take(n)?;
                self.push(Object::Str(b.iter().map(|&c| c as char).collect()));
            }
            b'C' | b'B' | 0x8e | 0x96 => {
                let n = self.length(match op {
                    b'C' => 1,
                    b'B' => 4,
                    _ => 8,
                })?;
                let b = self.take(n)?.to_vec();
                self.push(Object::Bytes(b));
            }
            b')' => self.push(Object::Tuple(Vec::new())),
            b't' => {
                let items = self.pop_mark()?;
                self.push(Object::Tuple(items));
            }
            0x85..=0x87 => {
                let n = usize::from(op - 0x84);
                if self.stack.len() < n {
                    return Err("a tuple of more items than the stack holds".into());
                }
                let items = self.stack.split_off(self.stack.len() - n);
                self.push(Object::Tuple(items));
            }
            b']' => self.push(Object::List(Vec::new())),
            b'l' => {
                let items = self.pop_mark()?;
                self.push(Object::List(items));
            }
            b'a' => {
                let item = self.pop()?;
                let list = self.top()?;
                self.extend_list(list, vec![item])?;
            }
            b'e' => {
                let items = self.pop_mark()?;
                let list = self.top()?;
                self.extend_list(list, items)?;
            }
            b'}' => self.push(Object::Dict(Vec::new())),
            b'd' => {
                let items = self.pop_mark()?;
                self.push(Object::Dict(Vec::new()));
                let dict = self.top()?;
                self.extend_dict(dict, items)?;
            }
            b's' => {
                let value = self.pop()?;
                let key = self.pop()?;
                let dict = self.top()?;
                self.extend_dict(dict, vec![key, value])?;
            }
            b'u' => {
                let items = self.pop_mark()?;
                let dict = self.top()?;
                self.extend_dict(dict, items)?;
            }
            b'c' => {
                let module = self.line()?.to_string();
                let name = self.line()?.to_string();
                self.push(Object::Global(module, name));
            }
            0x93 => {
                let name = self.pop()?;
                let module = self.pop()?;
                match (&self.objects[module], &self.objects[name]) {
                    (Object::Str(m), Object::Str(n)) => {
                        let global = Object::Global(m.clone(), n.clone());
                        self.push(global);
                    }
                    _ => return Err("STACK_GLOBAL of names that are not str".into()),
                }
            }
            b'R' => {
                let args = self.pop()?;
                let callable = self.pop()?;
                self.call(callable, args)?;
            }
            0x81 => {
                let args = self.pop()?;
                let class = self.pop()?;
                self.call(class, args)?;
            }
            b'b' => {
                let state = self.pop()?;
                let object = self.top()?;
                match &mut self.objects[object] {
                    Object::Instance { state: s, .. } => *s = Some(state),
                    _ => return Err("BUILD of something that is not an instance".into()),
                }
            }
            other => {
                return Err(format!(
                    "opcode 0x{other:02x} is not one that Python or NumPy write for lists, dicts, numbers, strings and arrays"
                ))
            }
        }
        Ok(false)
    }
}

/// Reads one pickled value from `bytes` (trailing bytes after `STOP` are an error).
pub fn read(bytes: &[u8]) -> Result<PyValue, PickleError> {
    let mut machine = Machine {
        bytes,
        at: 0,
        objects: Vec::new(),
        stack: Vec::new(),
        marks: Vec::new(),
        memo: HashMap::new(),
    };
    let root = machine.run()?;
    if machine.at != bytes.len() {
        return Err(format!(
            "{} bytes follow the pickle's end",
            bytes.len() - machine.at
        ));
    }
    PyValue::from_object(&machine.objects, root, 0)
}

/// The NumPy modules that hold `_reconstruct` and `scalar` (NumPy 1 and 2).
fn is_multiarray(module: &str) -> bool {
    matches!(
        module,
        "numpy.core.multiarray" | "numpy._core.multiarray" | "numpy.core._multiarray_umath"
    )
}

/// A dtype: its kind (`f`, `i`, `u`, `b`, `O`), item size and byte order.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DType {
    kind: char,
    size: usize,
    big_endian: bool,
}

impl DType {
    fn name(&self) -> String {
        match self.kind {
            'O' => "|O".into(),
            'b' => "|b1".into(),
            _ if self.size == 1 => format!("|{}1", self.kind),
            _ => format!(
                "{}{}{}",
                if self.big_endian { '>' } else { '<' },
                self.kind,
                self.size
            ),
        }
    }

    /// The element at `b` (size bytes) as f64.
    fn number(&self, b: &[u8]) -> Result<f64, PickleError> {
        let mut x = [0u8; 8];
        x[..b.len()].copy_from_slice(b);
        if self.big_endian {
            x[..b.len()].reverse();
        }
        let bits = u64::from_le_bytes(x);
        Ok(match (self.kind, self.size) {
            ('f', 8) => f64::from_bits(bits),
            ('f', 4) => f64::from(f32::from_bits(bits as u32)),
            ('f', 2) => half_to_f64(bits as u16),
            ('i', n) => {
                let shift = 64 - 8 * n as u32;
                (((bits << shift) as i64) >> shift) as f64
            }
            ('u', _) => bits as f64,
            ('b', 1) => f64::from(u8::from(bits != 0)),
            (kind, size) => return Err(format!("dtype {kind}{size} is not a number type")),
        })
    }
}

/// An IEEE half-precision float.
fn half_to_f64(h: u16) -> f64 {
    let sign = if h & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exponent = i32::from((h >> 10) & 0x1f);
    let fraction = f64::from(h & 0x3ff);
    sign * match exponent {
        0 => fraction * 2f64.powi(-24),
        31 if fraction == 0.0 => f64::INFINITY,
        31 => f64::NAN,
        e => (1.0 + fraction / 1024.0) * 2f64.powi(e - 15),
    }
}

impl PyValue {
    /// The value of arena object `id`.
    fn from_object(objects: &[Object], id: usize, depth: usize) -> Result<PyValue, PickleError> {
        if depth > MAX_DEPTH {
            return Err(format!(
                "values nested deeper than {MAX_DEPTH} levels (or a cycle)"
            ));
        }
        let value = |i: usize| PyValue::from_object(objects, i, depth + 1);
        Ok(match &objects[id] {
            Object::None => PyValue::None,
            Object::Bool(b) => PyValue::Bool(*b),
            Object::Int(i) => PyValue::Int(*i),
            Object::Float(f) => PyValue::Float(*f),
            Object::Str(s) => PyValue::Str(s.clone()),
            Object::Bytes(b) => PyValue::Bytes(b.clone()),
            Object::List(items) | Object::Tuple(items) => {
                PyValue::List(items.iter().map(|&i| value(i)).collect::<Result<_, _>>()?)
            }
            Object::Dict(items) => PyValue::Dict(
                items
                    .iter()
                    .map(|&(k, v)| Ok((value(k)?, value(v)?)))
                    .collect::<Result<_, PickleError>>()?,
            ),
            Object::Global(m, n) => return Err(format!("a bare reference to {m}.{n}")),
            Object::Instance { class, args, state } => {
                let (module, name) = (class.0.as_str(), class.1.as_str());
                match (module, name) {
                    (m, "_reconstruct") if is_multiarray(m) => {
                        let state = state.ok_or("a NumPy array without its state")?;
                        array(objects, state, depth)?
                    }
                    (m, "scalar") if is_multiarray(m) => {
                        let [d, data] = args[..] else {
                            return Err("a NumPy scalar without its dtype and bytes".into());
                        };
                        let dtype = dtype(objects, d)?;
                        match &objects[data] {
                            Object::Bytes(b) if b.len() == dtype.size => {
                                let x = dtype.number(b)?;
                                match dtype.kind {
                                    'f' => PyValue::Float(x),
                                    'b' => PyValue::Bool(x != 0.0),
                                    _ => PyValue::Int(x as i64),
                                }
                            }
                            _ => {
                                return Err("a NumPy scalar whose bytes do not fit its dtype".into())
                            }
                        }
                    }
                    _ => {
                        return Err(format!(
                        "an object of class {module}.{name}, which the dataset formats do not hold"
                    ))
                    }
                }
            }
        })
    }
}

/// A `numpy.dtype` instance: its name argument (`f8`, `O8`, ...) and the byte order of its
/// state.
fn dtype(objects: &[Object], id: usize) -> Result<DType, PickleError> {
    let Object::Instance { class, args, state } = &objects[id] else {
        return Err("an array whose dtype is not a numpy.dtype".into());
    };
    if class.1 != "dtype" {
        return Err(format!("an array whose dtype is a {}.{}", class.0, class.1));
    }
    let name = match args.first().map(|&a| &objects[a]) {
        Some(Object::Str(s)) => s.clone(),
        _ => return Err("a numpy.dtype without a name".into()),
    };
    let mut chars = name.chars();
    let kind = chars.next().ok_or("a numpy.dtype with an empty name")?;
    let size: usize = chars
        .as_str()
        .parse()
        .map_err(|_| format!("dtype `{name}` (known: bool, int, uint, float, object)"))?;
    if !matches!(
        (kind, size),
        ('f', 2 | 4 | 8) | ('i' | 'u', 1 | 2 | 4 | 8) | ('b', 1) | ('O', _)
    ) {
        return Err(format!(
            "dtype `{name}` (known: bool, int, uint, float up to 64 bits, object)"
        ));
    }
    let big_endian = match state.map(|s| &objects[s]) {
        Some(Object::Tuple(t)) => {
            matches!(t.get(1).map(|&o| &objects[o]), Some(Object::Str(s)) if s == ">")
        }
        _ => false,
    };
    Ok(DType {
        kind,
        size,
        big_endian,
    })
}

/// The array of a `_reconstruct` state `(version, shape, dtype, fortran_order, data)`.
fn array(objects: &[Object], state: usize, depth: usize) -> Result<PyValue, PickleError> {
    let Object::Tuple(parts) = &objects[state] else {
        return Err("a NumPy array whose state is not a tuple".into());
    };
    let [_, shape, dtype_id, fortran, data] = parts[..] else {
        return Err("a NumPy array state that is not (version, shape, dtype, order, data)".into());
    };
    let shape: Vec<usize> = match &objects[shape] {
        Object::Tuple(dims) => dims
            .iter()
            .map(|&d| match objects[d] {
                Object::Int(n) if n >= 0 => Ok(n as usize),
                _ => Err("a NumPy array shape that is not non-negative ints".to_string()),
            })
            .collect::<Result<_, _>>()?,
        _ => return Err("a NumPy array shape that is not a tuple".into()),
    };
    let count = shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or("a NumPy array too large to hold")?;
    let dtype = dtype(objects, dtype_id)?;
    let fortran = matches!(objects[fortran], Object::Bool(true));
    let mut data = match (&objects[data], dtype.kind) {
        (Object::List(items), 'O') => {
            if items.len() != count {
                return Err(format!(
                    "an object array of shape {shape:?} holding {} items",
                    items.len()
                ));
            }
            ArrayData::Objects(
                items
                    .iter()
                    .map(|&i| PyValue::from_object(objects, i, depth + 1))
                    .collect::<Result<_, _>>()?,
            )
        }
        (Object::Bytes(b), kind) if kind != 'O' => {
            if Some(b.len()) != count.checked_mul(dtype.size) {
                return Err(format!(
                    "an array of shape {shape:?} and dtype {} holding {} bytes",
                    dtype.name(),
                    b.len()
                ));
            }
            ArrayData::Numbers(
                b.chunks(dtype.size)
                    .map(|c| dtype.number(c))
                    .collect::<Result<_, _>>()?,
            )
        }
        _ => {
            return Err(format!(
                "array data that does not fit dtype {}",
                dtype.name()
            ))
        }
    };
    if fortran && shape.len() > 1 {
        data = to_c_order(data, &shape);
    }
    Ok(PyValue::Array(NdArray {
        shape,
        dtype: dtype.name(),
        data,
    }))
}

/// Elements in Fortran (column-major) order rearranged into C order.
fn to_c_order(data: ArrayData, shape: &[usize]) -> ArrayData {
    let n = shape.iter().product::<usize>();
    let source = |c: usize| {
        // C index c → multi-index → Fortran index.
        let (mut rest, mut f, mut stride) = (c, 0, 1);
        let mut index = vec![0; shape.len()];
        for (k, &d) in shape.iter().enumerate().rev() {
            index[k] = rest % d.max(1);
            rest /= d.max(1);
        }
        for (k, &d) in shape.iter().enumerate() {
            f += index[k] * stride;
            stride *= d;
        }
        f
    };
    match data {
        ArrayData::Numbers(v) => ArrayData::Numbers((0..n).map(|c| v[source(c)]).collect()),
        ArrayData::Objects(v) => ArrayData::Objects((0..n).map(|c| v[source(c)].clone()).collect()),
    }
}

/// Writes `value` as a protocol 2 pickle that `pickle.load` (and so `np.load(...,
/// allow_pickle=True)`) reads back: numeric arrays as NumPy float64 arrays
/// (`numpy.core.multiarray._reconstruct`, which NumPy 1 and 2 both load), object arrays with
/// their items.
pub fn write(value: &PyValue) -> Vec<u8> {
    let mut out = vec![0x80, 2];
    write_value(value, &mut out);
    out.push(b'.');
    out
}

fn write_value(value: &PyValue, out: &mut Vec<u8>) {
    match value {
        PyValue::None => out.push(b'N'),
        PyValue::Bool(b) => out.push(if *b { 0x88 } else { 0x89 }),
        PyValue::Int(i) => write_int(*i, out),
        PyValue::Float(f) => {
            out.push(b'G');
            out.extend_from_slice(&f.to_be_bytes());
        }
        PyValue::Str(s) => {
            out.push(b'X');
            out.extend_from_slice(&(s.len() as u32).to_le_bytes());
            out.extend_from_slice(s.as_bytes());
        }
        PyValue::Bytes(b) => write_bytes(b, out),
        PyValue::List(items) => {
            out.extend_from_slice(b"](");
            for item in items {
                write_value(item, out);
            }
            out.push(b'e');
        }
        PyValue::Dict(items) => {
            out.extend_from_slice(b"}(");
            for (k, v) in items {
                write_value(k, out);
                write_value(v, out);
            }
            out.push(b'u');
        }
        PyValue::Array(a) => write_array(a, out),
    }
}

fn write_int(i: i64, out: &mut Vec<u8>) {
    if let Ok(small) = i32::try_from(i) {
        out.push(b'J');
        out.extend_from_slice(&small.to_le_bytes());
    } else {
        out.push(0x8a);
        out.push(8);
        out.extend_from_slice(&i.to_le_bytes());
    }
}

fn write_bytes(b: &[u8], out: &mut Vec<u8>) {
    out.push(b'B');
    out.extend_from_slice(&(b.len() as u32).to_le_bytes());
    out.extend_from_slice(b);
}

fn write_global(module: &str, name: &str, out: &mut Vec<u8>) {
    out.push(b'c');
    out.extend_from_slice(module.as_bytes());
    out.push(b'\n');
    out.extend_from_slice(name.as_bytes());
    out.push(b'\n');
}

fn write_array(a: &NdArray, out: &mut Vec<u8>) {
    // _reconstruct(ndarray, (0,), b'b'), then BUILD with (1, shape, dtype, False, data).
    write_global("numpy.core.multiarray", "_reconstruct", out);
    write_global("numpy", "ndarray", out);
    out.push(b'(');
    write_int(0, out);
    out.push(b't');
    write_bytes(b"b", out);
    out.extend_from_slice(&[0x87, b'R', b'(']);
    write_int(1, out);
    out.push(b'(');
    for &d in &a.shape {
        write_int(d as i64, out);
    }
    out.push(b't');
    let (name, order) = match a.data {
        ArrayData::Numbers(_) => ("f8", "<"),
        ArrayData::Objects(_) => ("O8", "|"),
    };
    write_global("numpy", "dtype", out);
    write_value(&PyValue::Str(name.into()), out);
    out.extend_from_slice(&[0x89, 0x88, 0x87, b'R', b'(']);
    write_int(3, out);
    write_value(&PyValue::Str(order.into()), out);
    out.extend_from_slice(b"NNN");
    write_int(-1, out);
    write_int(-1, out);
    write_int(if name == "O8" { 63 } else { 0 }, out);
    out.extend_from_slice(b"tb");
    out.push(0x89);
    match &a.data {
        ArrayData::Numbers(v) => {
            let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
            write_bytes(&bytes, out);
        }
        ArrayData::Objects(v) => write_value(&PyValue::List(v.clone()), out),
    }
    out.extend_from_slice(b"tb");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_values_read_back() {
        let value = PyValue::Dict(vec![
            (PyValue::Str("x".into()), PyValue::Float(0.1)),
            (PyValue::Str("n".into()), PyValue::Int(-5_000_000_000)),
            (
                PyValue::Str("a".into()),
                PyValue::Array(NdArray {
                    shape: vec![2, 3],
                    dtype: "<f8".into(),
                    data: ArrayData::Numbers(vec![1.0, -2.5, 3.0, f64::MIN_POSITIVE, 5.0, 6.0]),
                }),
            ),
            (
                PyValue::Str("l".into()),
                PyValue::List(vec![PyValue::Bool(true), PyValue::None]),
            ),
        ]);
        assert_eq!(read(&write(&value)).unwrap(), value);
    }

    #[test]
    fn half_floats_and_fortran_order() {
        assert_eq!(half_to_f64(0x3c00), 1.0);
        assert_eq!(half_to_f64(0xc000), -2.0);
        assert_eq!(half_to_f64(0x0001), 2f64.powi(-24));
        // [[1, 2, 3], [4, 5, 6]] stored column by column.
        let f = ArrayData::Numbers(vec![1.0, 4.0, 2.0, 5.0, 3.0, 6.0]);
        assert_eq!(
            to_c_order(f, &[2, 3]),
            ArrayData::Numbers(vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
        );
    }

    #[test]
    fn broken_pickles_are_errors_not_panics() {
        let good = write(&PyValue::List(vec![PyValue::Float(1.0); 3]));
        for cut in 0..good.len() {
            assert!(read(&good[..cut]).is_err(), "cut at {cut}");
        }
        assert!(read(b"\x80\x02cos\nsystem\n(X\x02\x00\x00\x00lstR.")
            .unwrap_err()
            .contains("os.system"));
        // A list that contains itself.
        assert!(read(b"\x80\x02]q\x00h\x00a.")
            .unwrap_err()
            .contains("cycle"));
    }
}
