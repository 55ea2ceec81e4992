#pragma once
// Plain values to bytes and back, for the messages between ranks (cluster.h): little-
// endian as this x86-64 machine stores them, each value at its own size. A reader that
// runs out of bytes throws ClusterError; nothing is read past the end.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/core/error.h"

namespace illum {

// Something went wrong between ranks: a lost rank, a malformed message, a rank's error.
class ClusterError : public Error {
  public:
    using Error::Error;
};

class ByteWriter {
  public:
    template <typename T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    void putString(std::string_view text) {
        put(uint64_t(text.size()));
        bytes_.append(text);
    }
    template <typename T>
    void putVector(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>);
        put(uint64_t(values.size()));
        if (!values.empty())
            bytes_.append(reinterpret_cast<const char*>(values.data()),
                          values.size() * sizeof(T));
    }
    void append(const void* data, size_t size) {
        bytes_.append(static_cast<const char*>(data), size);
    }
    std::string take() { return std::move(bytes_); }

  private:
    std::string bytes_;
};

class ByteReader {
  public:
    explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}
    template <typename T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        T value;
        std::memcpy(&value, take(sizeof value), sizeof value);
        return value;
    }
    std::string getString() {
        uint64_t size = get<uint64_t>();
        return std::string(take(size), size_t(size));
    }
    template <typename T>
    std::vector<T> getVector() {
        uint64_t count = get<uint64_t>();
        if (count > remaining() / sizeof(T)) fail();
        std::vector<T> values(static_cast<size_t>(count));
        if (count > 0)  // an empty vector's data() may be null, which memcpy may not see
            std::memcpy(values.data(), take(count * sizeof(T)), count * sizeof(T));
        return values;
    }
    const char* take(uint64_t size) {
        if (size > remaining()) fail();
        const char* data = bytes_.data() + used_;
        used_ += size_t(size);
        return data;
    }
    size_t remaining() const { return bytes_.size() - used_; }

  private:
    [[noreturn]] static void fail() {
        throw ClusterError("a message between ranks ended early (malformed)");
    }
    std::string_view bytes_;
    size_t used_ = 0;
};

}  // namespace illum
