#include "io/results/PvdCollection.h"

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace keelson::results {

namespace {

std::string escapeXml(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string unescapeXml(const std::string& text)
{
    static const std::pair<const char*, char> entities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool replaced = false;
        if (text[i] == '&') {
            for (const auto& [entity, character] : entities) {
                const std::string_view e(entity);
                if (text.compare(i, e.size(), e) == 0) {
                    out += character;
                    i += e.size();
                    replaced = true;
                    break;
                }
            }
        }
        if (!replaced) out += text[i++];
    }
    return out;
}

// The value of attribute `name` inside one element's text, e.g. timestep="0.5".
bool attribute(const std::string& element, const std::string& name, std::string& value)
{
    std::size_t at = 0;
    while ((at = element.find(name, at)) != std::string::npos) {
        const bool startsWord =
            at == 0 || std::isspace(static_cast<unsigned char>(element[at - 1]));
        std::size_t i = at + name.size();
        while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i]))) ++i;
        if (!startsWord || i >= element.size() || element[i] != '=') {
            at += name.size();
            continue;
        }
        ++i;
        while (i < element.size() && std::isspace(static_cast<unsigned char>(element[i]))) ++i;
        if (i >= element.size() || (element[i] != '"' && element[i] != '\'')) return false;
        const char quote = element[i];
        const std::size_t end = element.find(quote, i + 1);
        if (end == std::string::npos) return false;
        value = unescapeXml(element.substr(i + 1, end - i - 1));
        return true;
    }
    return false;
}

std::string formatTime(double time)
{
    // Shortest text that reads back to the same double.
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, time);
    return std::string(text, result.ptr);
}

}  // namespace

std::vector<PvdEntry> readPvd(const std::filesystem::path& pvdFile)
{
    std::ifstream in(pvdFile);
    if (!in) throw std::runtime_error("cannot open the collection " + pvdFile.string());
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (text.find("<VTKFile") == std::string::npos ||
        text.find("Collection") == std::string::npos) {
        throw std::runtime_error(pvdFile.string() + " is not a ParaView collection (.pvd)");
    }
    std::vector<PvdEntry> entries;
    std::size_t at = 0;
    while ((at = text.find("<DataSet", at)) != std::string::npos) {
        const std::size_t end = text.find('>', at);
        if (end == std::string::npos) {
            throw std::runtime_error(pvdFile.string() + ": unterminated <DataSet element");
        }
        const std::string element = text.substr(at + 8, end - at - 8);
        std::string timeText;
        PvdEntry entry;
        if (!attribute(element, "timestep", timeText) || !attribute(element, "file", entry.file)) {
            throw std::runtime_error(pvdFile.string() +
                                     ": a <DataSet> entry lacks its timestep or file attribute");
        }
        const auto parsed =
            std::from_chars(timeText.data(), timeText.data() + timeText.size(), entry.time);
        if (parsed.ec != std::errc() || parsed.ptr != timeText.data() + timeText.size()) {
            throw std::runtime_error(pvdFile.string() + ": timestep '" + timeText +
                                     "' is not a number");
        }
        entries.push_back(std::move(entry));
        at = end;
    }
    return entries;
}

PvdCollection::PvdCollection(std::filesystem::path pvdFile) : file_(std::move(pvdFile)) {}

PvdCollection PvdCollection::continueExisting(std::filesystem::path pvdFile)
{
    PvdCollection collection(std::move(pvdFile));
    if (std::filesystem::exists(collection.file_)) collection.entries_ = readPvd(collection.file_);
    return collection;
}

void PvdCollection::add(double time, const std::string& relativeFile)
{
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const PvdEntry& e) { return e.time >= time; }),
                   entries_.end());
    entries_.push_back({time, relativeFile});
    save();
}

void PvdCollection::save() const
{
    if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path());
    std::filesystem::path temporary = file_;
    temporary += ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::trunc);
        out << "<?xml version=\"1.0\"?>\n"
            << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
            << "  <Collection>\n";
        for (const PvdEntry& e : entries_) {
            out << "    <DataSet timestep=\"" << formatTime(e.time)
                << "\" group=\"\" part=\"0\" file=\"" << escapeXml(e.file) << "\"/>\n";
        }
        out << "  </Collection>\n</VTKFile>\n";
        out.flush();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error("cannot write the collection " + temporary.string() +
                                     " (is the folder writable and the disk not full?)");
        }
    }
    std::filesystem::rename(temporary, file_);
}

}  // namespace keelson::results
