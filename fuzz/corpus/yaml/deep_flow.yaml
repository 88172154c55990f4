name: x
parameters: {a: [[[[[[[[1]]]]]]]]}
