"""Reading PNML files, ISO/IEC 15909-2 P/T nets and PIPE's dialect, into a Net."""
