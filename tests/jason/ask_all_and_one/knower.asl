price(apple, 3).
price(pear, 5).
price(plum, 1).
+price(fig, X) <- .print("fig is ", X).
