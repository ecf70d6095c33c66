#include "export/split_opaque_uniforms.hpp"

#include <cstring>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <spirv-tools/libspirv.h>
#include <glslang/SPIRV/spirv.hpp>

#include "core/error.hpp"

namespace parallax {
namespace {

// One instruction's words, and the offsets of the words that name ids it uses (not its result).
struct Instruction {
    std::vector<std::uint32_t> words;
    std::vector<std::uint16_t> used_ids;

    spv::Op opcode() const { return spv::Op(words[0] & spv::OpCodeMask); }
};

struct Module {
    std::vector<std::uint32_t> header;  // five words: [3] is the id bound
    std::vector<Instruction> instructions;
};

Instruction make_instruction(spv::Op opcode, std::vector<std::uint32_t> operands,
                             std::vector<std::uint16_t> used_ids) {
    Instruction i;
    i.words.push_back(std::uint32_t(operands.size() + 1) << spv::WordCountShift | opcode);
    i.words.insert(i.words.end(), operands.begin(), operands.end());
    i.used_ids = std::move(used_ids);
    return i;
}

bool is_id_operand(spv_operand_type_t t) {
    return t == SPV_OPERAND_TYPE_ID || t == SPV_OPERAND_TYPE_TYPE_ID ||
           t == SPV_OPERAND_TYPE_MEMORY_SEMANTICS_ID || t == SPV_OPERAND_TYPE_SCOPE_ID;
}

// SPIRV-Tools' parser knows which operands of every opcode are ids.
Module parse(const std::vector<std::uint32_t>& spirv) {
    Module m;
    if (spirv.size() < 5) {
        throw Error("export: the SPIR-V module is truncated");
    }
    m.header.assign(spirv.begin(), spirv.begin() + 5);
    const auto on_instruction = [](void* user, const spv_parsed_instruction_t* parsed) {
        Instruction i;
        i.words.assign(parsed->words, parsed->words + parsed->num_words);
        for (std::uint16_t k = 0; k < parsed->num_operands; ++k) {
            if (is_id_operand(parsed->operands[k].type)) {
                i.used_ids.push_back(parsed->operands[k].offset);
            }
        }
        static_cast<Module*>(user)->instructions.push_back(std::move(i));
        return SPV_SUCCESS;
    };
    spv_context context = spvContextCreate(SPV_ENV_UNIVERSAL_1_0);
    const spv_result_t result =
        spvBinaryParse(context, &m, spirv.data(), spirv.size(), nullptr, on_instruction, nullptr);
    spvContextDestroy(context);
    if (result != SPV_SUCCESS) {
        throw Error("export: SPIRV-Tools could not read the SPIR-V module");
    }
    return m;
}

// A literal string operand: UTF-8, nul-terminated, packed four bytes per word.
std::string read_string(const std::vector<std::uint32_t>& words, std::size_t first) {
    std::string s;
    for (std::size_t w = first; w < words.size(); ++w) {
        for (int b = 0; b < 4; ++b) {
            const char c = char((words[w] >> (8 * b)) & 0xFF);
            if (c == '\0') {
                return s;
            }
            s += c;
        }
    }
    return s;
}

std::vector<std::uint32_t> string_words(const std::string& s) {
    std::vector<std::uint32_t> words(s.size() / 4 + 1, 0);
    std::memcpy(words.data(), s.data(), s.size());  // the zero padding ends it
    return words;
}

bool is_type_declaration(spv::Op op) {
    return op >= spv::OpTypeVoid && op <= spv::OpTypeForwardPointer;
}

// Where the debug section's names end: annotations, types, or OpModuleProcessed follow them.
bool ends_the_names(spv::Op op) {
    return op == spv::OpModuleProcessed || op == spv::OpDecorate || op == spv::OpMemberDecorate ||
           op == spv::OpDecorationGroup || op == spv::OpGroupDecorate ||
           op == spv::OpGroupMemberDecorate || op == spv::OpDecorateId ||
           op == spv::OpDecorateString || op == spv::OpMemberDecorateString ||
           is_type_declaration(op);
}

// What the module declares that the split needs to know.
struct Declarations {
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> struct_members;
    std::unordered_set<std::uint32_t> holds_sampler;  // opaque types and structs holding one
    std::unordered_set<std::uint32_t> opaque;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> pointer;  // (class, pointee)
    std::unordered_map<std::uint32_t, std::uint32_t> pointee;
    std::unordered_map<std::uint32_t, std::uint32_t> int_constant;
    std::unordered_set<std::uint32_t> int_types;
    std::unordered_map<std::uint32_t, std::string> name;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> member_name;
    std::unordered_map<std::uint32_t, std::uint32_t> binding, descriptor_set;  // OpDecorate's

    // A struct type that holds a sampler somewhere inside: an access chain must go deeper.
    bool is_split(std::uint32_t type) const {
        return struct_members.count(type) && holds_sampler.count(type);
    }
};

Declarations read_declarations(const Module& m) {
    Declarations d;
    for (const Instruction& i : m.instructions) {
        const std::vector<std::uint32_t>& w = i.words;
        switch (i.opcode()) {
            case spv::OpName:
                d.name[w[1]] = read_string(w, 2);
                break;
            case spv::OpMemberName:
                d.member_name[{w[1], w[2]}] = read_string(w, 3);
                break;
            case spv::OpDecorate:
                if (w[2] == spv::DecorationBinding) {
                    d.binding[w[1]] = w[3];
                } else if (w[2] == spv::DecorationDescriptorSet) {
                    d.descriptor_set[w[1]] = w[3];
                }
                break;
            case spv::OpTypeImage:
            case spv::OpTypeSampler:
            case spv::OpTypeSampledImage:
                d.opaque.insert(w[1]);
                d.holds_sampler.insert(w[1]);
                break;
            case spv::OpTypeArray:
            case spv::OpTypeRuntimeArray:
                if (d.opaque.count(w[2])) {
                    d.opaque.insert(w[1]);
                    d.holds_sampler.insert(w[1]);
                }
                break;
            case spv::OpTypeStruct:
                d.struct_members[w[1]].assign(w.begin() + 2, w.end());
                for (std::size_t k = 2; k < w.size(); ++k) {
                    if (d.holds_sampler.count(w[k])) {
                        d.holds_sampler.insert(w[1]);
                    }
                }
                break;
            case spv::OpTypePointer:
                d.pointer[{w[2], w[3]}] = w[1];
                d.pointee[w[1]] = w[3];
                break;
            case spv::OpTypeInt:
                d.int_types.insert(w[1]);
                break;
            case spv::OpConstant:
                if (d.int_types.count(w[1])) {
                    d.int_constant[w[2]] = w[3];
                }
                break;
            default:
                break;
        }
    }
    return d;
}

// One member path of a split uniform that holds no sampler inside: a variable of its own.
struct Leaf {
    std::uint32_t type = 0;
    std::string name;
    // Among the uniform's samplers, in member order; -1: no sampler. An array of samplers counts
    // as one (BakedData has none; GL would give it one binding per element).
    int sampler_index = -1;
    std::uint32_t variable = 0;  // 0 until the shader is seen to read it
};

struct SplitUniform {
    std::uint32_t type = 0;  // the struct
    std::string name;
    std::map<std::vector<std::uint32_t>, Leaf> leaves;
};

void add_leaves(const Declarations& d, std::uint32_t type, std::vector<std::uint32_t>& path,
                const std::string& name, SplitUniform& split, int& samplers) {
    const std::vector<std::uint32_t>& members = d.struct_members.at(type);
    for (std::uint32_t k = 0; k < members.size(); ++k) {
        const auto named = d.member_name.find({type, k});
        const std::string member =
            name + "_" + (named != d.member_name.end() ? named->second : std::to_string(k));
        path.push_back(k);
        if (d.is_split(members[k])) {
            add_leaves(d, members[k], path, member, split, samplers);
        } else {
            Leaf& leaf = split.leaves[path];
            leaf.type = members[k];
            leaf.name = member;
            leaf.sampler_index = d.opaque.count(members[k]) ? samplers++ : -1;
        }
        path.pop_back();
    }
}

bool is_access_chain(spv::Op op) {
    return op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain;
}

// A pointer into a split uniform that has not reached a leaf yet.
struct Inside {
    std::uint32_t variable;
    std::vector<std::uint32_t> path;
    std::uint32_t type;  // the struct at `path`
};

std::vector<std::uint32_t> words_of(const Module& m) {
    std::vector<std::uint32_t> out = m.header;
    for (const Instruction& i : m.instructions) {
        out.insert(out.end(), i.words.begin(), i.words.end());
    }
    return out;
}

}  // namespace

std::vector<std::uint32_t> split_opaque_struct_uniforms(const std::vector<std::uint32_t>& spirv) {
    Module m = parse(spirv);
    const Declarations d = read_declarations(m);

    std::map<std::uint32_t, SplitUniform> splits;
    std::unordered_map<std::uint32_t, Inside> inside;
    for (const Instruction& i : m.instructions) {
        const std::vector<std::uint32_t>& w = i.words;
        if (i.opcode() == spv::OpVariable && w[3] == spv::StorageClassUniformConstant &&
            d.is_split(d.pointee.at(w[1]))) {
            SplitUniform& split = splits[w[2]];
            split.type = d.pointee.at(w[1]);
            const auto named = d.name.find(w[2]);
            split.name = named != d.name.end() ? named->second : "_" + std::to_string(w[2]);
            std::vector<std::uint32_t> path;
            int samplers = 0;
            add_leaves(d, split.type, path, split.name, split, samplers);
            inside[w[2]] = {w[2], {}, split.type};
        }
    }
    if (splits.empty()) {
        return spirv;
    }

    // Every access chain into a split uniform: one that stops inside it is dropped (its result
    // is only the base of deeper chains); one that reaches a leaf is replaced by the leaf's
    // variable, or by a chain from it when it goes on inside the leaf. Bases precede their
    // chains: a definition dominates its uses, and blocks come before the blocks they dominate.
    std::uint32_t bound = m.header[3];
    std::unordered_map<std::uint32_t, std::uint32_t> becomes;
    std::vector<Instruction> rewritten;
    for (Instruction& i : m.instructions) {
        const std::vector<std::uint32_t>& w = i.words;
        if (!is_access_chain(i.opcode()) || !inside.count(w[3])) {
            rewritten.push_back(std::move(i));
            continue;
        }
        Inside node = inside.at(w[3]);
        std::size_t k = 4;
        for (; k < w.size() && d.is_split(node.type); ++k) {
            const auto index = d.int_constant.find(w[k]);
            if (index == d.int_constant.end()) {
                throw Error("export: a struct member is chosen by a value that is not a constant");
            }
            node.path.push_back(index->second);
            node.type = d.struct_members.at(node.type).at(index->second);
        }
        if (d.is_split(node.type)) {
            inside[w[2]] = node;
            continue;
        }
        Leaf& leaf = splits.at(node.variable).leaves.at(node.path);
        if (leaf.variable == 0) {
            leaf.variable = bound++;
        }
        if (k == w.size()) {
            becomes[w[2]] = leaf.variable;
            continue;
        }
        std::vector<std::uint32_t> operands = {w[1], w[2], leaf.variable};
        std::vector<std::uint16_t> used = {1, 3};
        for (; k < w.size(); ++k) {
            used.push_back(std::uint16_t(operands.size() + 1));
            operands.push_back(w[k]);
        }
        rewritten.push_back(make_instruction(i.opcode(), std::move(operands), std::move(used)));
    }

    // The leaves' declarations: names where the debug section's names end, bindings before the
    // first type, pointer types and variables after every other global (their types all precede).
    std::vector<Instruction> names, decorations, globals;
    for (auto& [variable, split] : splits) {
        const auto binding = d.binding.find(variable);
        const auto set = d.descriptor_set.find(variable);
        for (auto& [path, leaf] : split.leaves) {
            if (leaf.variable == 0) {
                continue;
            }
            std::vector<std::uint32_t> name = {leaf.variable};
            const std::vector<std::uint32_t> text = string_words(leaf.name);
            name.insert(name.end(), text.begin(), text.end());
            names.push_back(make_instruction(spv::OpName, std::move(name), {1}));
            if (leaf.sampler_index >= 0 && binding != d.binding.end()) {
                decorations.push_back(
                    make_instruction(spv::OpDecorate,
                                     {leaf.variable, spv::DecorationBinding,
                                      binding->second + std::uint32_t(leaf.sampler_index)},
                                     {1}));
            }
            if (leaf.sampler_index >= 0 && set != d.descriptor_set.end()) {
                decorations.push_back(make_instruction(
                    spv::OpDecorate, {leaf.variable, spv::DecorationDescriptorSet, set->second},
                    {1}));
            }
            const auto found = d.pointer.find({spv::StorageClassUniformConstant, leaf.type});
            std::uint32_t pointer = found != d.pointer.end() ? found->second : 0;
            if (pointer == 0) {
                pointer = bound++;
                globals.push_back(
                    make_instruction(spv::OpTypePointer,
                                     {pointer, spv::StorageClassUniformConstant, leaf.type}, {3}));
            }
            globals.push_back(make_instruction(
                spv::OpVariable, {pointer, leaf.variable, spv::StorageClassUniformConstant}, {1}));
        }
    }
    const auto leaves_of = [&](std::uint32_t variable) {
        std::vector<std::uint32_t> ids;
        for (const auto& [path, leaf] : splits.at(variable).leaves) {
            if (leaf.variable != 0) {
                ids.push_back(leaf.variable);
            }
        }
        return ids;
    };

    Module out{m.header, {}};
    out.header[3] = bound;
    bool names_placed = false, decorations_placed = false, globals_placed = false;
    for (Instruction& i : rewritten) {
        const spv::Op op = i.opcode();
        std::vector<std::uint32_t>& w = i.words;
        if (!names_placed && ends_the_names(op)) {
            out.instructions.insert(out.instructions.end(), names.begin(), names.end());
            names_placed = true;
        }
        if (!decorations_placed && is_type_declaration(op)) {
            out.instructions.insert(out.instructions.end(), decorations.begin(), decorations.end());
            decorations_placed = true;
        }
        if (!globals_placed && op == spv::OpFunction) {
            out.instructions.insert(out.instructions.end(), globals.begin(), globals.end());
            globals_placed = true;
        }
        // The split uniforms' own name, decorations and variable go.
        if ((op == spv::OpName || op == spv::OpDecorate || op == spv::OpVariable) &&
            splits.count(w[op == spv::OpVariable ? 2 : 1])) {
            continue;
        }
        if (op == spv::OpEntryPoint) {
            // SPIR-V 1.4 lists every global the entry point uses: the leaves replace the uniform.
            std::vector<std::uint32_t> interface_ids;
            // Its operands: the execution model, the function, the name, then the interface.
            const std::size_t interface_start = i.used_ids.size() > 1 ? i.used_ids[1] : w.size();
            std::vector<std::uint32_t> operands(w.begin() + 1, w.begin() + interface_start);
            for (std::size_t k = 1; k < i.used_ids.size(); ++k) {
                const std::uint32_t id = w[i.used_ids[k]];
                const std::vector<std::uint32_t> ids =
                    splits.count(id) ? leaves_of(id) : std::vector<std::uint32_t>{id};
                interface_ids.insert(interface_ids.end(), ids.begin(), ids.end());
            }
            std::vector<std::uint16_t> used = {std::uint16_t(i.used_ids.front())};
            for (const std::uint32_t id : interface_ids) {
                used.push_back(std::uint16_t(operands.size() + 1));
                operands.push_back(id);
            }
            i = make_instruction(op, std::move(operands), std::move(used));
        }
        for (const std::uint16_t offset : i.used_ids) {
            if (inside.count(i.words[offset])) {
                const std::uint32_t variable = inside.at(i.words[offset]).variable;
                throw Error(fmt::format(
                    "export: '{}' is used whole, not member by member, which HLSL and Metal "
                    "cannot express (a struct holding samplers)",
                    splits.at(variable).name));
            }
            const auto leaf = becomes.find(i.words[offset]);
            if (leaf != becomes.end()) {
                i.words[offset] = leaf->second;
            }
        }
        out.instructions.push_back(std::move(i));
    }
    return words_of(out);
}

}  // namespace parallax
