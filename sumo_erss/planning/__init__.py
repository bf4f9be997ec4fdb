"""Planning: potential fields, sigmoid paths, the Planner protocol and the planners."""
