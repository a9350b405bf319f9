#pragma once
// The one setter behind the named builders of plain value types
// (FootViaPoint, GaitViaPoint): `with_forward(x)` and friends each return a
// copy with one field set, so each is a one-line call of this.
namespace landergait::detail {

template <class Point, class Field, class Value>
Point with_field(Point point, Field Point::*field, const Value& value) {
  point.*field = value;
  return point;
}

}  // namespace landergait::detail
