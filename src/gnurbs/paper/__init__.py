"""The two papers' experiments (an application on top of the library).

- :mod:`.reproduce`: Taheri et al. Sec. 4 (Tables 1-2, Figs 4 and 11), run by
  ``gnurbs reproduce``;
- :mod:`.examples`, :mod:`.torus`, :mod:`.bottle`: Xie & Qin (2001) Figs 8-11
  and the circle, listed by :mod:`.catalog`, run by ``gnurbs sculpt`` and drawn
  by :mod:`.figures`.

The library (:mod:`gnurbs.sculpt`, :mod:`gnurbs.fit`, ...) never imports this
package.
"""
