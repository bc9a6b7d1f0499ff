#include "json_writer.h"

#include <cmath>
#include <charconv>
#include <cstdio>

#include "number_format.h"

namespace demv {

void JsonWriter::value_prefix() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
}

void JsonWriter::open(char c) {
  value_prefix();
  out_ += c;
  first_.push_back(true);
}

void JsonWriter::close(char c) {
  first_.pop_back();
  out_ += c;
}

void JsonWriter::key(const std::string& k) {
  value_prefix();
  after_key_ = true;
  string(k);
  out_ += ':';
  after_key_ = true;
}

void JsonWriter::raw(const std::string& s) {
  value_prefix();
  out_ += s;
}

void JsonWriter::string(std::string_view s) {
  value_prefix();
  out_ += '"';
  for (char ch : s) {
    switch (ch) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          out_ += buf;
        } else {
          out_ += ch;
        }
    }
  }
  out_ += '"';
}

void JsonWriter::number(double v) {
  if (!std::isfinite(v)) {
    raw("null");
    return;
  }
  raw(format_number(v));
}

void JsonWriter::integer(long v) { raw(std::to_string(v)); }
void JsonWriter::boolean(bool b) { raw(b ? "true" : "false"); }
void JsonWriter::null() { raw("null"); }

void JsonWriter::yaml(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) {
    null();
  } else if (n.IsMap()) {
    begin_object();
    for (const auto& kv : n) {
      key(kv.first.as<std::string>());
      yaml(kv.second);
    }
    end_object();
  } else if (n.IsSequence()) {
    begin_array();
    for (const auto& e : n) yaml(e);
    end_array();
  } else {
    const std::string& s = n.Scalar();
    if (n.Tag() != "!" ) {  // unquoted scalars may be numbers or booleans
      if (s == "true" || s == "false") {
        boolean(s == "true");
        return;
      }
      double d = 0.0;
      if (YAML::convert<double>::decode(n, d) && std::isfinite(d)) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round-trip form
        raw(std::string(buf, r.ptr));
        return;
      }
    }
    string(s);
  }
}

}  // namespace demv
