//! Events inside one step: lift-off, the denominator of g_n and the domain located on the dense output, in both forms and with both methods; the --check rerun.
