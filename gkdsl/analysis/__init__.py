"""Questions asked of a net: state space, qualitative verdicts, measures, learned weights."""
