plant:
  ? [a, b]
  : 1
