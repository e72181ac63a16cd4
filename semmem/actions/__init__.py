"""Skills: the registry (entry-point group ``semmem.skills``) and the skills themselves.

- ``base``, ``registry``: the skill protocol and the name → code registry (the interface)
- ``pick``: ``PickSkill`` (grasp a part from above, take it to the output bin or keep it)
- ``place``: ``PlaceSkill`` (in / on a container, next to / left of … an object)
- ``replay``: ``ReplaySkill`` (repeat a taught demonstration on any object of its type)
- ``grasping``: the grasp that the skills share (arm choice, approach, close, tactile check)
- ``demonstration``: demonstrations as data (JSON) and recording them from a scripted run
"""
