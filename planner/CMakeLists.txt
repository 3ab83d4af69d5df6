# The planner library arrives with issue 3.
