"""The reachability-graph engine behind ``gkdsl check``: breadth-first, batched with numpy."""
