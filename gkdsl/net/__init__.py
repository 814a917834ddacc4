"""The Petri net model every stage shares, the helpers that build nets, and the PNML readers."""
