#include "app/batch/CommandOptions.h"

#include <cmath>
#include <stdexcept>

#include "app/batch/BatchCommands.h"

namespace keelson::batch {

std::string takeValue(const std::vector<std::string>& args, std::size_t& i)
{
    if (i + 1 >= args.size()) throw UsageError("option " + args[i] + " needs a value");
    return args[++i];
}

double parseNumber(const std::string& option, const std::string& text)
{
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value)) {
        throw UsageError(option + " '" + text + "' is not a number");
    }
    return value;
}

int parseCount(const std::string& option, const std::string& text)
{
    std::size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || value < 1) {
        throw UsageError("option " + option + " needs a whole number of at least 1, not '" + text +
                         "'");
    }
    return value;
}

}  // namespace keelson::batch
