"""orthoglide-sym: the Orthoglide's kinematics, dexterity and design strategies, verified against
Pashkevich, Wenger, Chablat, "Design Strategies for the Geometric Synthesis of Orthoglide-type
Mechanisms". The numeric functions come from generated/ (written by derivations/); this
runtime never imports sympy.
"""

__version__ = "0.1.0"
