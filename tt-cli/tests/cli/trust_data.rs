//! Outputs and sweeps that must not lose or overwrite data: an output that is an input, a link, a signal during a sweep or a final write, a damaged merge part, sweeps in constant memory.
