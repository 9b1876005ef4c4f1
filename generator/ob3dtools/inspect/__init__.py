"""Reading a file as its user asks: the IFF walk, ``show``, ``info``, ``validate``,
and where each value and place of a decoded document stands."""
