"""The paper's figures drawn from the live memory: (a) the prior knowledge (the is-tree, each
type's has-structure, the action individuals with their robot type, object type and skill),
(b) the scene graph (individuals with instance-of, colour, size, pose, and the relations
grounding computes), (c) what an episode of the history changed, marked on (a) and (b).

``build.build_figure`` makes the figure (``model``: boxes and links, no layout); ``dot`` lays
it out with Graphviz and renders SVG, PNG or PDF; ``web`` gives the operator's page the same
figure with the same layout as JSON. Nothing is imported here, so that a command that only
names the options (``options``) stays quick to start.
"""
