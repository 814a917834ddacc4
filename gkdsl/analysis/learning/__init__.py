"""GKQ_learning: the decision MDP of a task, Q-learning beside the exact optimum, the report."""
