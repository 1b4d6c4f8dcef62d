//! Generation of the policy teachers' demonstration sets (being written).
