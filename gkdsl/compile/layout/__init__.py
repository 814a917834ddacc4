"""Pass 6, the layout: rows, crossing reduction, columns, arc routes and names (engine.layout)."""
