//! How a [`ComplexPolicy`] is written and read: exactly as when it was a newtype of a list
//! of `Primitive(Vec<f64>)` newtypes, so that every save (postcard bodies from format 3
//! on, all RON in format 2) and demonstration file reads and writes byte for byte as
//! before. The newtype names are kept too: RON writes them when asked for struct names.
//!
//! Reading appends every primitive's values to one list, refusing a primitive whose size
//! differs from the first's with [`RaggedPolicy`]'s message (no flat policy can hold it);
//! a policy whose primitives all have the wrong size reads, and the save's checks refuse
//! it naming the primitive (`memory_check.rs`), as before.

use std::fmt;

use serde::de::{self, DeserializeSeed, Deserializer, SeqAccess, Visitor};
use serde::ser::{Serialize, Serializer};

use crate::math::Real;
use crate::world::{ComplexPolicy, RaggedPolicy};

/// The name of the newtype a policy was.
const POLICY: &str = "ComplexPolicy";
/// The name of the newtype a primitive was.
const PRIMITIVE: &str = "Primitive";
/// The most values reserved ahead from a sequence's announced length (a damaged length
/// must not allocate): 512 KiB, over 4,000 YuMi primitives.
const MAX_RESERVED: usize = 1 << 16;

impl Serialize for ComplexPolicy {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_newtype_struct(POLICY, &Primitives(self))
    }
}

/// The policy's primitives as a sequence.
struct Primitives<'a>(&'a ComplexPolicy);

impl Serialize for Primitives<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.primitives().map(PrimitiveValues))
    }
}

/// One primitive's values, as the newtype it was.
struct PrimitiveValues<'a>(&'a [Real]);

impl Serialize for PrimitiveValues<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_newtype_struct(PRIMITIVE, self.0)
    }
}

impl<'de> serde::Deserialize<'de> for ComplexPolicy {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_newtype_struct(POLICY, PolicyVisitor)
    }
}

/// Reads the policy newtype around its list of primitives.
struct PolicyVisitor;

impl<'de> Visitor<'de> for PolicyVisitor {
    type Value = ComplexPolicy;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("a policy: a list of primitives, each a list of numbers")
    }

    fn visit_newtype_struct<D: Deserializer<'de>>(self, inner: D) -> Result<Self::Value, D::Error> {
        inner.deserialize_seq(PrimitivesVisitor)
    }

    /// The newtype as a one-field tuple, which the derived reader also took.
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        seq.next_element_seed(PrimitivesSeed)?
            .ok_or_else(|| de::Error::invalid_length(0, &self))
    }
}

/// Reads the list of primitives into one flat list of values.
struct PrimitivesSeed;

impl<'de> DeserializeSeed<'de> for PrimitivesSeed {
    type Value = ComplexPolicy;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Self::Value, D::Error> {
        deserializer.deserialize_seq(PrimitivesVisitor)
    }
}

struct PrimitivesVisitor;

impl<'de> Visitor<'de> for PrimitivesVisitor {
    type Value = ComplexPolicy;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("a list of primitives, each a list of numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut parameters = Vec::new();
        let mut primitives = 0;
        let mut width = 0;
        while let Some(found) = seq.next_element_seed(PrimitiveSeed(&mut parameters))? {
            if primitives == 0 {
                width = found;
                // A postcard list announces its length: the rest then fits exactly.
                let rest = seq.size_hint().unwrap_or(0).saturating_mul(found);
                parameters.reserve_exact(rest.min(MAX_RESERVED));
            } else if found != width {
                return Err(de::Error::custom(RaggedPolicy {
                    primitive: primitives,
                    expected: width,
                    found,
                }));
            }
            primitives += 1;
        }
        Ok(ComplexPolicy::from_flat(parameters, primitives))
    }
}

/// Appends one primitive's values to the policy's list; its value is how many it read.
struct PrimitiveSeed<'a>(&'a mut Vec<Real>);

impl<'de> DeserializeSeed<'de> for PrimitiveSeed<'_> {
    type Value = usize;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<usize, D::Error> {
        deserializer.deserialize_newtype_struct(PRIMITIVE, self)
    }
}

impl<'de> Visitor<'de> for PrimitiveSeed<'_> {
    type Value = usize;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("a primitive: a list of numbers")
    }

    fn visit_newtype_struct<D: Deserializer<'de>>(self, inner: D) -> Result<usize, D::Error> {
        inner.deserialize_seq(Values(self.0))
    }

    /// The newtype as a one-field tuple, which the derived reader also took.
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<usize, A::Error> {
        seq.next_element_seed(Values(self.0))?
            .ok_or_else(|| de::Error::invalid_length(0, &"a primitive: a list of numbers"))
    }
}

/// Appends a list of numbers; its value is how many.
struct Values<'a>(&'a mut Vec<Real>);

impl<'de> DeserializeSeed<'de> for Values<'_> {
    type Value = usize;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<usize, D::Error> {
        deserializer.deserialize_seq(self)
    }
}

impl<'de> Visitor<'de> for Values<'_> {
    type Value = usize;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("a list of numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<usize, A::Error> {
        let start = self.0.len();
        // The first primitive's announced length sizes the policy's list for it alone (a
        // one-primitive policy then needs no shrinking); the rest is reserved after it.
        self.0
            .reserve_exact(seq.size_hint().unwrap_or(0).min(MAX_RESERVED));
        while let Some(value) = seq.next_element::<Real>()? {
            self.0.push(value);
        }
        Ok(self.0.len() - start)
    }
}

#[cfg(test)]
#[path = "policy_serde_tests.rs"]
mod tests;
