-- A real client: headless Neovim opens a script with hal lsp configured and
-- writes the diagnostics it received (vim.diagnostic.get) as JSON.
-- Environment: HAL (the executable), HAL_FILE (the script), HAL_OUT (where
-- to write), HAL_COUNT (how many diagnostics to wait for, at most 20 s).
-- Uses vim.lsp.start_client + buf_attach_client: Debian 12's Neovim is 0.7,
-- which has no vim.lsp.start.
local hal, file, out = os.getenv("HAL"), os.getenv("HAL_FILE"), os.getenv("HAL_OUT")
local count = tonumber(os.getenv("HAL_COUNT"))
vim.cmd("edit " .. vim.fn.fnameescape(file))
local buf = vim.api.nvim_get_current_buf()
local id = vim.lsp.start_client({ name = "hal", cmd = { hal, "lsp" }, root_dir = vim.fn.fnamemodify(file, ":h") })
vim.lsp.buf_attach_client(buf, id)
vim.wait(20000, function() return #vim.diagnostic.get(buf) >= count end, 20)
local list = {}
for _, d in ipairs(vim.diagnostic.get(buf)) do
  table.insert(list, { code = d.code, lnum = d.lnum, col = d.col, end_lnum = d.end_lnum, end_col = d.end_col,
                       message = d.message, source = d.source })
end
table.sort(list, function(a, b) return a.lnum < b.lnum or (a.lnum == b.lnum and a.col < b.col) end)
vim.fn.writefile({ vim.fn.json_encode(list) }, out)
vim.lsp.stop_client(id)
vim.cmd("qa!")
