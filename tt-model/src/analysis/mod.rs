//! The paper's analysis of the tippe top (its main equation, threshold,
//! tumbling solutions, minimal surface): see issue 4.
