//! Inputs whose meaning must not be lost: the contact point across the axis, out-of-domain eval lines, parameters named like the state, values double precision cannot carry.
